#include "radius_expansion.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>

#include "pendular/deep_overlaps.hpp"
#include "pendular/error.hpp"
#include "pendular/registry.hpp"
#include "wall_servo.hpp"

namespace pendular::stage {

PENDULAR_REGISTER_PLUGIN(Stage, RadiusExpansion, "radius-expansion")

std::string RadiusExpansion::summary() {
  return "grow generated radii to full size in fixed walls with the preparation friction, then relax";
}

std::vector<ParameterSpec> RadiusExpansion::parameters() {
  return {
      ParameterSpec::real("friction", "1").defaults_to(0.0).at_least(0).at_most(10).described(
          "inter-particle friction while growing (paper: 0 for dense, 0.9 for loose samples)"),
      ParameterSpec::integer("growth_steps").defaults_to(20000.0).at_least(1).described(
          "steps over which the radii grow linearly to full size"),
      ParameterSpec::integer("update_interval").defaults_to(50.0).at_least(1).described(
          "steps between radius updates (each rebuilds the pair constants); at most growth_steps"),
      ParameterSpec::integer("relax_steps").defaults_to(5000.0).at_least(0).described(
          "steps at full size before the stage ends"),
      ParameterSpec::boolean("bridges").defaults_to(false).described("capillary bridges act during this stage"),
  };
}

RadiusExpansion::RadiusExpansion(const ParameterSet& p)
    : friction_(p.real("friction")),
      growth_steps_(p.integer("growth_steps")),
      update_interval_(p.integer("update_interval")),
      relax_steps_(p.integer("relax_steps")),
      bridges_(p.boolean("bridges")) {
  // Each update grows the radii to where they stand one interval later (control): an
  // interval longer than the growth put them at full size on the stage's first step,
  // and the overlap that followed was blamed on growth_steps.
  if (update_interval_ > growth_steps_)
    throw InputError("update_interval = " + std::to_string(update_interval_) + " is refused: it exceeds growth_steps = " +
                     std::to_string(growth_steps_) +
                     ", so the radii would reach full size at the stage's first step; allowed: update_interval at most "
                     "growth_steps");
}

void RadiusExpansion::begin(StageContext& ctx) {
  if (ctx.sim.particles().full_radius.size() != ctx.sim.particles().size())
    throw InputError("stages: radius-expansion needs generated particles (particles.generate), not a data file.");
  Material m = ctx.sim.material();
  m.friction = friction_;
  ctx.sim.set_material(m);
  stop_walls(ctx.sim.walls());
  scale0_ = ctx.sim.particles().radius[0] / ctx.sim.particles().full_radius[0];
  start_step_ = ctx.sim.step_count();
}

void RadiusExpansion::apply_scale(StageContext& ctx, double scale) const {
  Particles& p = ctx.sim.particles();
  for (size_t i = 0; i < p.size(); ++i) p.radius[i] = scale * p.full_radius[i];
  p.update_mass(ctx.density);
  ctx.sim.refresh_particles();
}

void RadiusExpansion::control(StageContext& ctx) {
  const long k = ctx.sim.step_count() - start_step_;
  if (k > growth_steps_ || k % update_interval_ != 0) return;
  const double f = std::min(1.0, static_cast<double>(k + update_interval_) / static_cast<double>(growth_steps_));
  apply_scale(ctx, scale0_ + (1.0 - scale0_) * f);
}

bool RadiusExpansion::done(const StageContext& ctx) const {
  return ctx.sim.step_count() - start_step_ >= growth_steps_ + relax_steps_;
}

bool RadiusExpansion::ends_with_next_step(const StageContext& ctx) const {
  return ctx.sim.step_count() + 1 - start_step_ >= growth_steps_ + relax_steps_;
}

double RadiusExpansion::progress(const StageContext& ctx) const {
  return std::min(1.0, static_cast<double>(ctx.sim.step_count() - start_step_) /
                           static_cast<double>(growth_steps_ + relax_steps_));
}

long RadiusExpansion::steps_left_at_most(const StageContext& ctx) const {
  return std::max(0L, growth_steps_ + relax_steps_ - (ctx.sim.step_count() - start_step_));
}

StageOutcome RadiusExpansion::outcome(const StageContext& ctx) const {
  const DeepOverlaps d = deep_overlaps(ctx.sim.particles(), &ctx.sim.walls());
  if (d.deep() == 0) return {};
  char why[400];
  std::snprintf(why, sizeof why,
                "at full size %ld contacts overlap by more than %g %% of the smaller radius (deepest %.3g %%; p = %.4g "
                "Pa): the box cannot hold the particles at this solid fraction, or the growth was too fast "
                "(growth_steps) or undamped (restitution 1)",
                d.deep(), 100 * kDeepOverlap, 100 * d.worst(), ctx.now.p);
  spdlog::warn("radius-expansion: {}; the next stage starts from forces Hertz-Mindlin is not meant for", why);
  StageOutcome o;
  o.target_reached = false;
  o.why_not = why;
  return o;
}

std::string RadiusExpansion::save_state() const {
  return encode_state({{"scale0", scale0_}, {"start_step", static_cast<double>(start_step_)}});
}

void RadiusExpansion::load_state(const std::string& s) {
  auto kv = decode_state(s);
  scale0_ = kv["scale0"];
  start_step_ = static_cast<long>(kv["start_step"]);
}

}  // namespace pendular::stage
