#pragma once
// `cvode`: a reference integrator for few-particle verification scenes. Each engine
// step is one initial value problem for the whole state (positions, velocities and
// angular velocities of every sphere), integrated by SUNDIALS CVODE (Adams, variable
// order and step, or BDF) to `rel_tol`, with the forces evaluated at every state CVODE
// asks for. It has no time-step error of its own beyond the tolerance: against it the
// error of velocity Verlet at the scene's time step is measured (pendular verify,
// integrator.cvode.*). Its cost is tens of force evaluations per step: a few spheres,
// not a sample.
//
// Limits, refused or stated rather than approximated:
// - frictionless scenes only: a contact's tangential spring is a history carried from
//   step to step, not a state of the ODE (the engine refuses the integrator where
//   friction acts);
// - walls are held where they are during a step and moved after it (servo stages
//   are for velocity Verlet);
// - contact onset inside a step is a kink in the right-hand side; CVODE's error control
//   resolves it by shrinking its step there.
#include <memory>
#include <string>
#include <vector>

#include "pendular/integrator.hpp"
#include "pendular/numerics/cvode.hpp"
#include "pendular/parameters.hpp"

namespace pendular::integrator {

class CvodeReference : public Integrator {
 public:
  explicit CvodeReference(const ParameterSet& p);
  ~CvodeReference() override;
  static std::string summary();
  static std::vector<ParameterSpec> parameters();

  void first_half(Particles& p, double dt) const override;
  void second_half(Particles& p, double dt) const override;
  bool whole_step() const override { return true; }
  bool frictionless_only() const override { return true; }
  void advance(Particles& p, double dt, ForceField& forces) const override;
  std::string description() const override;

  // Over the steps so far: CVODE's internal steps and right-hand-side evaluations.
  long internal_steps() const { return internal_steps_; }
  long force_evaluations() const { return evaluations_; }

 private:
  double rel_tol_;
  double abs_tol_;
  long max_steps_;
  bool stiff_;
  // The solver is rebuilt when the particle count changes; the pointers are the
  // current step's (advance() is const for the engine, the solver is its cache).
  mutable std::unique_ptr<numerics::CvodeIntegrator> ode_;
  mutable size_t n_ = 0;
  mutable Particles* particles_ = nullptr;
  mutable ForceField* forces_ = nullptr;
  mutable double length_scale_ = 1.0, velocity_scale_ = 1.0, spin_scale_ = 1.0;
  mutable long internal_steps_ = 0, evaluations_ = 0;
  mutable std::vector<double> y0_;
};

}  // namespace pendular::integrator
