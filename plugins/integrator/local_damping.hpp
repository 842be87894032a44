#pragma once
// `local-damping`: velocity Verlet with Cundall's non-viscous local damping (Cundall &
// Strack 1979; PFC's "local damping", YADE's NewtonIntegrator damping): every component
// of the force (and torque) on a particle is reduced when it drives the particle's motion
// and increased when it opposes it,
//   F_d = F - alpha |F| sign(v),   T_d = T - alpha |T| sign(w)   (component by component),
// with the velocity v at the time the force acts. It removes kinetic energy at a rate
// set by alpha alone, independent of any stiffness or mass, and leaves a static state
// (v = 0) exactly as it is: the tool for preparation and consolidation, where only the
// equilibrium state matters. It is not physical dynamics: a shearing stage run with it
// gets a warning (Integrator::physical() is false).
//
// One step, as `velocity-verlet` (kick-drift-kick) with each kick damped:
//   first_half:  v += (F - alpha |F| sign(v)) / m dt/2, x += v dt (v: the full-step velocity)
//   second_half: v += (F - alpha |F| sign(v*)) / m dt/2, v* = v + F/m dt/2, the
//                undamped estimate of the full-step velocity at which the new force acts.
// alpha = 0 is velocity Verlet, bit for bit. For a particle oscillating on a spring the
// amplitude falls by sqrt((1 - alpha) / (1 + alpha)) each half period (pendular verify,
// integrator.local-damping.*).
#include <string>
#include <vector>

#include "pendular/integrator.hpp"
#include "pendular/parameters.hpp"

namespace pendular::integrator {

class LocalDamping : public Integrator {
 public:
  explicit LocalDamping(const ParameterSet& p);
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void first_half(Particles& p, double dt) const override;
  void second_half(Particles& p, double dt) const override;
  bool particle_local() const override { return true; }
  void first_half(Particles& p, double dt, size_t begin, size_t end) const override;
  void second_half(Particles& p, double dt, size_t begin, size_t end) const override;
  bool physical() const override { return damping_ == 0.0; }
  std::string description() const override;

  double damping() const { return damping_; }

 private:
  double damping_;
};

}  // namespace pendular::integrator
