#include "cvode_reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pendular/error.hpp"
#include "pendular/registry.hpp"

namespace pendular::integrator {

PENDULAR_REGISTER_PLUGIN(Integrator, CvodeReference, "cvode")

std::string CvodeReference::summary() {
  return "reference integrator for few-particle verification scenes: each step an ODE of the whole state solved by "
         "SUNDIALS CVODE to rel_tol (frictionless scenes only)";
}

std::vector<ParameterSpec> CvodeReference::parameters() {
  return {
      ParameterSpec::real("rel_tol", "1")
          .defaults_to(1e-12)
          .at_least(1e-14)
          .at_most(1e-3)
          .described("CVODE's relative tolerance on every state (1e-10 leaves a normal impact's restitution 3e-5 "
                     "off: the contact's onset is a kink in the right-hand side; 1e-12 leaves 1e-9)"),
      ParameterSpec::real("abs_tol", "1")
          .defaults_to(1e-14)
          .at_least(1e-16)
          .at_most(1e-3)
          .described("CVODE's absolute tolerance, on states scaled by the smallest radius R (positions), R / dt "
                     "(velocities) and 1 / dt (angular velocities)"),
      ParameterSpec::integer("max_steps")
          .defaults_to(100000.0)
          .at_least(10)
          .at_most(1e8)
          .described("CVODE's internal steps allowed in one engine step; more is an error, never a result"),
      ParameterSpec::choice("method", {"adams", "bdf"})
          .defaults_to("adams")
          .described("adams: variable-order Adams-Moulton with fixed-point iteration (non-stiff); bdf: BDF with "
                     "Newton and a dense Jacobian (stiff, for many contacts at a large time step)"),
  };
}

CvodeReference::CvodeReference(const ParameterSet& p)
    : rel_tol_(p.real("rel_tol")),
      abs_tol_(p.real("abs_tol")),
      max_steps_(p.integer("max_steps")),
      stiff_(p.choice("method") == "bdf") {}

CvodeReference::~CvodeReference() = default;

std::string CvodeReference::description() const {
  std::ostringstream os;
  os << "cvode (" << (stiff_ ? "bdf" : "adams") << ", rel_tol " << rel_tol_ << ")";
  return os.str();
}

void CvodeReference::first_half(Particles&, double) const {
  throw std::logic_error("cvode integrates whole steps (advance()); first_half is never called");
}
void CvodeReference::second_half(Particles&, double) const {
  throw std::logic_error("cvode integrates whole steps (advance()); second_half is never called");
}

void CvodeReference::advance(Particles& p, double dt, ForceField& forces) const {
  const size_t n = p.size();
  particles_ = &p;
  forces_ = &forces;
  length_scale_ = *std::min_element(p.radius.begin(), p.radius.end());
  velocity_scale_ = length_scale_ / dt;
  spin_scale_ = 1.0 / dt;
  if (!ode_ || n != n_) {
    n_ = n;
    numerics::CvodeOptions o;
    o.rel_tol = rel_tol_;
    o.abs_tol = abs_tol_;
    o.max_steps = max_steps_;
    o.stiff = stiff_;
    o.what = "the cvode integrator's step (" + std::to_string(n) + " particles)";
    // State, scaled to O(1): x / R, v / (R / dt), w dt, each as x..., y..., z...
    ode_ = std::make_unique<numerics::CvodeIntegrator>(
        static_cast<int>(9 * n), [this](double, const double* y, double* ydot) {
          Particles& q = *particles_;
          const size_t m = q.size();
          Vec3Array* fields[3] = {&q.position, &q.velocity, &q.angular_velocity};
          const double scale[3] = {length_scale_, velocity_scale_, spin_scale_};
          for (int f = 0; f < 3; ++f) {
            std::vector<double>* comp[3] = {&fields[f]->x, &fields[f]->y, &fields[f]->z};
            for (int c = 0; c < 3; ++c)
              for (size_t i = 0; i < m; ++i) (*comp[c])[i] = y[(3 * f + c) * m + i] * scale[f];
          }
          forces_->evaluate(q);
          const std::vector<double>* v[3] = {&q.velocity.x, &q.velocity.y, &q.velocity.z};
          const std::vector<double>* F[3] = {&q.force.x, &q.force.y, &q.force.z};
          const std::vector<double>* T[3] = {&q.torque.x, &q.torque.y, &q.torque.z};
          for (int c = 0; c < 3; ++c)
            for (size_t i = 0; i < m; ++i) {
              ydot[c * m + i] = (*v[c])[i] / length_scale_;
              ydot[(3 + c) * m + i] = (*F[c])[i] * q.inv_mass[i] / velocity_scale_;
              ydot[(6 + c) * m + i] = (*T[c])[i] * q.inv_inertia[i] / spin_scale_;
            }
          ++evaluations_;
        },
        o);
  }
  y0_.resize(9 * n);
  const Vec3Array* fields[3] = {&p.position, &p.velocity, &p.angular_velocity};
  const double scale[3] = {length_scale_, velocity_scale_, spin_scale_};
  for (int f = 0; f < 3; ++f) {
    const std::vector<double>* comp[3] = {&fields[f]->x, &fields[f]->y, &fields[f]->z};
    for (int c = 0; c < 3; ++c)
      for (size_t i = 0; i < n; ++i) y0_[(3 * f + c) * n + i] = (*comp[c])[i] / scale[f];
  }
  ode_->reset(0.0, y0_.data());
  const auto r = ode_->advance(dt);
  internal_steps_ += ode_->steps();
  // The state at the step's end (the last right-hand side may have been elsewhere).
  Vec3Array* out[3] = {&p.position, &p.velocity, &p.angular_velocity};
  for (int f = 0; f < 3; ++f) {
    std::vector<double>* comp[3] = {&out[f]->x, &out[f]->y, &out[f]->z};
    for (int c = 0; c < 3; ++c)
      for (size_t i = 0; i < n; ++i) (*comp[c])[i] = r.y[(3 * f + c) * n + i] * scale[f];
  }
}

}  // namespace pendular::integrator
