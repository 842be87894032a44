#include "triaxial_compression.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pendular/error.hpp"
#include "pendular/registry.hpp"

namespace pendular::stage {

PENDULAR_REGISTER_PLUGIN(Stage, TriaxialCompression, "triaxial-compression")

std::string TriaxialCompression::summary() {
  return "axial walls at a constant strain rate, lateral walls servo-controlled to a constant lateral stress";
}

std::vector<ParameterSpec> TriaxialCompression::parameters() {
  return {
      ParameterSpec::real("lateral_stress", "Pa").defaults_to(10e3).above(0).at_most(1e10).described(
          "lateral total boundary stress held constant (paper: 10 kPa)"),
      ParameterSpec::real("strain_rate", "1/s").defaults_to(5.0).above(0).at_most(1e6).described(
          "axial compression rate (engineering strain per second)"),
      ParameterSpec::real("ramp_strain", "1").defaults_to(0.0).at_least(0).below(0.9).described(
          "axial strain over which the rate rises linearly (in time) from 0 to strain_rate; 0: the full rate from "
          "the first step. A sudden start sends a stress wave through the sample whose q can exceed the material's "
          "peak at high rates (paper scale at 150 /s: 18.7 kPa in the first 1e-5 of strain against a peak of ~14)"),
      ParameterSpec::real("max_axial_strain", "1").defaults_to(0.3).above(0).below(0.9).described(
          "the test ends at this axial strain (paper: the critical state, >= 0.3)"),
      ParameterSpec::real("lateral_max_strain_rate", "1/s").defaults_to(0.0).at_least(0).at_most(1e6).described(
          "largest strain rate of the lateral servo; 0: 4 x strain_rate"),
      ParameterSpec::real("servo_gain", "1").defaults_to(4.0).above(0).at_most(100).described(
          "proportional gain: wall speed = gain x max speed x relative stress error (saturated at the max speed); "
          "higher: smaller steady error, less stable"),
      ParameterSpec::real("servo_smoothing", "1").defaults_to(100.0).at_least(1).described(
          "steps of the moving average of wall stresses the lateral servo acts on"),
      ParameterSpec::integer("servo_integral_steps").defaults_to(0.0).at_least(0).described(
          "integral action of the lateral servo: steps over which the relative stress error accumulates into the "
          "wall speed; 0: proportional only (a dilating sample then holds the lateral stress a few per cent high)"),
      ParameterSpec::boolean("bridges").defaults_to(true).described("capillary bridges act during this stage"),
  };
}

TriaxialCompression::TriaxialCompression(const ParameterSet& p)
    : lateral_stress_(p.real("lateral_stress")),
      rate_(p.real("strain_rate")),
      max_strain_(p.real("max_axial_strain")),
      lateral_rate_max_(p.real("lateral_max_strain_rate") > 0 ? p.real("lateral_max_strain_rate") : 4.0 * p.real("strain_rate")),
      bridges_(p.boolean("bridges")),
      smoothing_(p.real("servo_smoothing")),
      gain_(p.real("servo_gain")),
      integral_steps_(static_cast<double>(p.integer("servo_integral_steps"))),
      ramp_time_(2.0 * p.real("ramp_strain") / p.real("strain_rate")) {
  if (p.real("ramp_strain") >= p.real("max_axial_strain"))
    throw InputError("ramp_strain = " + std::to_string(p.real("ramp_strain")) +
                     " is refused: the ramp must end before max_axial_strain = " +
                     std::to_string(p.real("max_axial_strain")) + "; allowed: a ramp_strain below max_axial_strain");
}

void TriaxialCompression::begin(StageContext& ctx) {
  l0_ = ctx.sim.walls().length(2);
  v0_ = ctx.sim.walls().volume();
  t0_ = ctx.sim.time();
  filter_ = StressFilter{};
  integral_[0] = integral_[1] = 0.0;
  lateral_error_sum_ = lateral_error_max_ = lateral_error_steps_ = 0.0;
}

void TriaxialCompression::control(StageContext& ctx) {
  WallBox& w = ctx.sim.walls();
  // Constant engineering strain rate: each axial wall moves at rate L0 / 2 inward
  // (after the ramp, if any).
  double rate = rate_;
  if (ramp_time_ > 0.0) rate *= std::clamp((ctx.sim.time() - t0_) / ramp_time_, 0.0, 1.0);
  w.upper(2).velocity = -0.5 * rate * l0_;
  w.lower(2).velocity = 0.5 * rate * l0_;
  // The lateral stress the walls held at the state after the last step (a constant
  // lateral stress is the test's premise: a proportional servo holds a dilating sample
  // a few per cent high, audit 22; summary.json says by how much).
  const double lateral_error = (0.5 * (ctx.now.sigma[0] + ctx.now.sigma[1]) - lateral_stress_) / lateral_stress_;
  lateral_error_sum_ += lateral_error;
  lateral_error_max_ = std::max(lateral_error_max_, std::fabs(lateral_error));
  lateral_error_steps_ += 1.0;
  filter_.update(ctx.now.sigma, smoothing_);
  for (int a = 0; a < 2; ++a)
    servo_axis_pi(w, a, filter_.value[a], lateral_stress_, lateral_rate_max_, gain_, integral_steps_, integral_[a]);
}

double TriaxialCompression::axial_strain_of(const WallBox& walls) const {
  return l0_ > 0 ? (l0_ - walls.length(2)) / l0_ : 0.0;
}

double TriaxialCompression::axial_strain(const StageContext& ctx) const { return axial_strain_of(ctx.sim.walls()); }

double TriaxialCompression::volumetric_strain(const StageContext& ctx) const {
  return v0_ > 0 ? (v0_ - ctx.sim.walls().volume()) / v0_ : 0.0;
}

bool TriaxialCompression::done(const StageContext& ctx) const { return axial_strain(ctx) >= max_strain_; }

bool TriaxialCompression::ends_with_next_step(const StageContext& ctx) const {
  // The walls after the step: the step moves them by velocity x time step, the same
  // operation as here, so the prediction is done()'s own test of that state.
  WallBox next = ctx.sim.walls();
  next.advance(ctx.sim.time_step());
  return axial_strain_of(next) >= max_strain_;
}

double TriaxialCompression::progress(const StageContext& ctx) const {
  return std::clamp(axial_strain(ctx) / max_strain_, 0.0, 1.0);
}

StageOutcome TriaxialCompression::outcome(const StageContext&) const {
  StageOutcome o;
  const double mean = lateral_error_steps_ > 0 ? lateral_error_sum_ / lateral_error_steps_ : 0.0;
  o.figures = {{"lateral_stress_error_mean", mean}, {"lateral_stress_error_max", lateral_error_max_}};
  // 2 %: beyond what the servo's smoothing and the sample's own fluctuation explain
  // (integral action holds the paper-scale runs within ~0.7 %, audit 22).
  if (std::fabs(mean) > 0.02) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "the lateral stress averaged %+.2f %% off its target %.6g Pa over the stage (largest %.2f %%)%s", 100 * mean,
                  lateral_stress_, 100 * lateral_error_max_,
                  integral_steps_ > 0 ? ""
                                      : " (the servo is proportional only: servo_integral_steps, e.g. 20000, removes "
                                        "a steady offset)");
    o.warning = text;
  }
  return o;
}

std::string TriaxialCompression::save_state() const {
  return encode_state({{"l0", l0_}, {"v0", v0_}, {"f0", filter_.value[0]}, {"f1", filter_.value[1]},
                       {"f2", filter_.value[2]}, {"primed", filter_.primed ? 1.0 : 0.0},
                       {"i0", integral_[0]}, {"i1", integral_[1]}, {"t0", t0_}, {"lsum", lateral_error_sum_},
                       {"lmax", lateral_error_max_}, {"lsteps", lateral_error_steps_}});
}

void TriaxialCompression::load_state(const std::string& s) {
  auto kv = decode_state(s);
  l0_ = kv["l0"];
  v0_ = kv["v0"];
  integral_[0] = kv["i0"];
  integral_[1] = kv["i1"];
  t0_ = kv["t0"];  // absent in states saved before the ramp existed: 0, unused (their ramp_strain is 0)
  // Absent in states saved before session 22: the figures then cover the steps after the resume.
  lateral_error_sum_ = kv["lsum"];
  lateral_error_max_ = kv["lmax"];
  lateral_error_steps_ = kv["lsteps"];
  const char* keys[3] = {"f0", "f1", "f2"};
  for (int a = 0; a < 3; ++a) filter_.value[a] = kv[keys[a]];
  filter_.primed = kv["primed"] != 0.0;
}

}  // namespace pendular::stage
