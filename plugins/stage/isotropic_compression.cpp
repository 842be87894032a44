#include "isotropic_compression.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "pendular/registry.hpp"

namespace pendular::stage {

PENDULAR_REGISTER_PLUGIN(Stage, IsotropicCompression, "isotropic-compression")

std::string IsotropicCompression::summary() {
  return "servo-controlled walls to a target isotropic stress, held to equilibrium; optional friction change";
}

std::vector<ParameterSpec> IsotropicCompression::parameters() {
  return {
      ParameterSpec::real("stress", "Pa").defaults_to(10e3).above(0).at_most(1e10).described(
          "target isotropic boundary stress (paper: 10 kPa)"),
      ParameterSpec::real("max_strain_rate", "1/s").defaults_to(20.0).above(0).at_most(1e6).described(
          "largest strain rate of the servo (bounds the inertial number)"),
      ParameterSpec::real("stress_tolerance", "1").defaults_to(0.01).above(0).at_most(1).described(
          "equilibrium: |sigma - target| / target on every axis below this"),
      ParameterSpec::real("unbalanced_force_tolerance", "1").defaults_to(0.01).above(0).at_most(1).described(
          "equilibrium: mean |net force| / mean |contact force| below this"),
      ParameterSpec::real("kinetic_energy_tolerance", "1").defaults_to(1e-5).above(0).at_most(1).described(
          "equilibrium: translational kinetic energy / (target stress x volume) below this (a sphere's spin "
          "about its centre moves no mass: a caged sphere can keep it for millions of steps)"),
      // Optional keys, not sentinels: "keep the current friction" is the key left out,
      // never a number a user can type (friction: -0.5 is refused).
      ParameterSpec::real("friction", "1").optional_key().at_least(0).at_most(10).described(
          "friction during compression; left out: keep the current one"),
      ParameterSpec::real("friction_after", "1").optional_key().at_least(0).at_most(10).described(
          "friction set after the first equilibrium, then re-equilibrated (paper: 0.5); a stage that reaches no "
          "equilibrium before max_steps sets it at its last step, warned, so that the stages after it run at it; "
          "left out: no change"),
      ParameterSpec::choice("friction_change_at", {"equilibrium", "stress"}).defaults_to("equilibrium").described(
          "when friction_after is applied (refused without it): at the first full equilibrium, or as soon as the "
          "stress is within tolerance on every axis (a frictionless packing creeps until it jams near solid "
          "fraction 0.64, so its full equilibrium lies far denser than a sample at the target stress)"),
      ParameterSpec::real("friction_change_tolerance", "1").optional_key().above(0).at_most(1).described(
          "with friction_change_at: stress, |sigma - target| / target on every axis that triggers the change; left "
          "out: "
          "stress_tolerance (a frictionless sample that creeps under the servo lags its target by a few per cent)"),
      ParameterSpec::integer("check_interval").defaults_to(200.0).at_least(1).described("steps between equilibrium checks"),
      ParameterSpec::integer("hold_samples").defaults_to(5.0).at_least(1).described(
          "consecutive checks that must pass"),
      ParameterSpec::integer("max_steps").defaults_to(2e6).at_least(1).described(
          "the stage ends here even without equilibrium (reported in summary.json)"),
      ParameterSpec::real("servo_gain", "1").defaults_to(4.0).above(0).at_most(100).described(
          "proportional gain: wall speed = gain x max speed x relative stress error (saturated at the max speed); "
          "higher: smaller steady error, less stable"),
      ParameterSpec::integer("servo_integral_steps").defaults_to(0.0).at_least(0).described(
          "integral action: steps over which the relative stress error accumulates into the wall speed; 0: "
          "proportional only (a creeping sample then lags its target)"),
      ParameterSpec::real("servo_smoothing", "1").defaults_to(100.0).at_least(1).described(
          "steps of the moving average of wall stresses the servo acts on"),
      ParameterSpec::boolean("bridges").defaults_to(true).described("capillary bridges act during this stage"),
  };
}

IsotropicCompression::IsotropicCompression(const ParameterSet& p)
    : stress_(p.real("stress")),
      rate_max_(p.real("max_strain_rate")),
      stress_tol_(p.real("stress_tolerance")),
      ufr_tol_(p.real("unbalanced_force_tolerance")),
      ke_tol_(p.real("kinetic_energy_tolerance")),
      friction_(p.optional_real("friction")),
      friction_after_(p.optional_real("friction_after")),
      change_at_stress_(p.choice("friction_change_at") == "stress"),
      change_tol_(p.optional_real("friction_change_tolerance").value_or(p.real("stress_tolerance"))),
      check_interval_(p.integer("check_interval")),
      hold_samples_(p.integer("hold_samples")),
      max_steps_(p.integer("max_steps")),
      smoothing_(p.real("servo_smoothing")),
      integral_steps_(static_cast<double>(p.integer("servo_integral_steps"))),
      gain_(p.real("servo_gain")),
      bridges_(p.boolean("bridges")) {
  // Keys that only say when friction_after is applied do nothing without it (a stage
  // copied from the consolidation without its friction_after kept them, silently).
  if (change_at_stress_ && !friction_after_)
    throw InputError("friction_change_at = stress is refused without friction_after: it says when friction_after is "
                     "applied, and this stage sets no friction; allowed: friction_after given, or friction_change_at "
                     "left out (or equilibrium)");
  if (p.has("friction_change_tolerance") && !(change_at_stress_ && friction_after_))
    throw InputError("friction_change_tolerance = " + p.to_text("friction_change_tolerance") +
                     " is refused: it is the tolerance of friction_change_at = stress, and this stage has " +
                     (friction_after_ ? "friction_change_at = equilibrium" : "no friction_after") +
                     "; allowed: friction_after with friction_change_at: stress, or friction_change_tolerance left out");
}

void IsotropicCompression::begin(StageContext& ctx) {
  if (friction_) {
    Material m = ctx.sim.material();
    m.friction = *friction_;
    ctx.sim.set_material(m);
  }
  phase_ = 0;
  friction_at_end_ = false;
  held_ = 0;
  start_step_ = ctx.sim.step_count();
  filter_ = StressFilter{};
  integral_[0] = integral_[1] = integral_[2] = 0.0;
}

namespace {
// The particles' translational kinetic energy [J]. The equilibrium test leaves out the
// rotational part: a sphere spinning about its centre moves no mass and loads its
// neighbours only through friction, which the unbalanced force ratio already bounds,
// while a lightly caged sphere can keep its spin for millions of steps (measured: a
// loose paper sample, 3,000 particles, held at 10 kPa with an unbalanced force ratio of
// 1e-5, kept 99.8 % of its kinetic energy in rotation, 92 % in one sphere at 1.5e5 rad/s,
// and never met the test on the whole kinetic energy). Summed only when the stress test
// has passed, once per check_interval: a serial pass costs nothing next to the steps.
double translational_kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.mass[i] *
         (p.velocity.x[i] * p.velocity.x[i] + p.velocity.y[i] * p.velocity.y[i] + p.velocity.z[i] * p.velocity.z[i]);
  return e;
}
}  // namespace

bool IsotropicCompression::in_equilibrium(const StageContext& ctx) const {
  // Before a friction change made "at stress", the stress alone decides.
  const bool by_stress = phase_ == 0 && friction_after_ && change_at_stress_;
  const double tol = by_stress ? change_tol_ : stress_tol_;
  for (int a = 0; a < 3; ++a)
    if (std::fabs(ctx.now.sigma[a] - stress_) > tol * stress_) return false;
  if (by_stress) return true;
  return ctx.now.unbalanced_force_ratio < ufr_tol_ &&
         translational_kinetic_energy(ctx.sim.particles()) < ke_tol_ * stress_ * ctx.now.volume;
}

void IsotropicCompression::control(StageContext& ctx) {
  WallBox& w = ctx.sim.walls();
  filter_.update(ctx.now.sigma, smoothing_);
  for (int a = 0; a < 3; ++a)
    servo_axis_pi(w, a, filter_.value[a], stress_, rate_max_, gain_, integral_steps_, integral_[a]);
  const long k = ctx.sim.step_count() - start_step_;
  // The last step of a stage that found no first equilibrium: friction_after is set
  // here all the same, so that the stages after it run at the friction asked for (a
  // shearing stage would otherwise shear at the preparation's friction, 0, in silence).
  if (phase_ == 0 && friction_after_ && k + 1 >= max_steps_) {
    Material m = ctx.sim.material();
    spdlog::warn("isotropic-compression: no equilibrium in {} steps (largest stress error {:.3g}); friction {} -> {} "
                 "(friction_after) set at the stage's last step, without the equilibrium it waits for: the stages "
                 "after it run at {} from a state not re-equilibrated at it",
                 max_steps_, best_error_, m.friction, *friction_after_, *friction_after_);
    m.friction = *friction_after_;
    ctx.sim.set_material(m);
    phase_ = 1;
    friction_at_end_ = true;
  }
  if (k % check_interval_ != 0 || phase_ == 2) return;
  double err = 0;
  for (int a = 0; a < 3; ++a) err = std::max(err, std::fabs(ctx.now.sigma[a] - stress_) / stress_);
  best_error_ = err;
  held_ = in_equilibrium(ctx) ? held_ + 1 : 0;
  if (held_ < hold_samples_) return;
  held_ = 0;
  if (phase_ == 0 && friction_after_) {
    Material m = ctx.sim.material();
    spdlog::info("isotropic-compression: equilibrium at {:.4g} Pa (e = {:.4f}); friction {} -> {}", ctx.now.p,
                 ctx.now.void_ratio, m.friction, *friction_after_);
    m.friction = *friction_after_;
    ctx.sim.set_material(m);
    phase_ = 1;
  } else {
    phase_ = 2;
    stop_walls(w);
  }
}

bool IsotropicCompression::done(const StageContext& ctx) const {
  if (phase_ == 2) return true;
  if (ctx.sim.step_count() - start_step_ >= max_steps_) {
    spdlog::warn("isotropic-compression: no equilibrium after {} steps (largest stress error {:.3g}); going on",
                 max_steps_, best_error_);
    return true;
  }
  return false;
}

bool IsotropicCompression::ends_with_next_step(const StageContext& ctx) const {
  // control() found the equilibrium (phase 2) or the budget ends with this step.
  return phase_ == 2 || ctx.sim.step_count() + 1 - start_step_ >= max_steps_;
}

double IsotropicCompression::progress(const StageContext& ctx) const {
  // Unknown length: the stress error is the best guide, capped by the step budget.
  const double by_steps = static_cast<double>(ctx.sim.step_count() - start_step_) / static_cast<double>(max_steps_);
  const double by_error = std::clamp(1.0 - best_error_, 0.0, 0.99);
  return std::max(by_steps, 0.5 * by_error + (phase_ >= 1 ? 0.4 : 0.0));
}

long IsotropicCompression::steps_left_at_most(const StageContext& ctx) const {
  return std::max(0L, max_steps_ - (ctx.sim.step_count() - start_step_));
}

StageOutcome IsotropicCompression::outcome(const StageContext&) const {
  if (phase_ == 2) return {};
  char why[200];
  std::snprintf(why, sizeof why, "no equilibrium after %ld steps%s (largest stress error %.3g at the last check)",
                max_steps_,
                friction_at_end_ ? " (friction_after set at its last step, without one)"
                : phase_ == 1    ? " (the second, after friction_after)"
                                 : "",
                best_error_);
  StageOutcome o;
  o.target_reached = false;
  o.why_not = why;
  return o;
}

std::string IsotropicCompression::save_state() const {
  return encode_state({{"phase", static_cast<double>(phase_)}, {"held", static_cast<double>(held_)},
                       {"start_step", static_cast<double>(start_step_)}, {"best_error", best_error_},
                       {"f0", filter_.value[0]}, {"f1", filter_.value[1]}, {"f2", filter_.value[2]},
                       {"primed", filter_.primed ? 1.0 : 0.0}, {"i0", integral_[0]}, {"i1", integral_[1]},
                       {"i2", integral_[2]}, {"friction_at_end", friction_at_end_ ? 1.0 : 0.0}});
}

void IsotropicCompression::load_state(const std::string& s) {
  auto kv = decode_state(s);
  phase_ = static_cast<int>(kv["phase"]);
  held_ = static_cast<long>(kv["held"]);
  start_step_ = static_cast<long>(kv["start_step"]);
  best_error_ = kv["best_error"];
  const char* keys[3] = {"f0", "f1", "f2"};
  for (int a = 0; a < 3; ++a) filter_.value[a] = kv[keys[a]];
  filter_.primed = kv["primed"] != 0.0;
  integral_[0] = kv["i0"];
  integral_[1] = kv["i1"];
  integral_[2] = kv["i2"];
  friction_at_end_ = kv["friction_at_end"] != 0.0;  // (absent from an older checkpoint: no)
}

}  // namespace pendular::stage
