#include "local_damping.hpp"

#include <cmath>
#include <cstddef>
#include <sstream>

#include "pendular/registry.hpp"

namespace pendular::integrator {

PENDULAR_REGISTER_PLUGIN(Integrator, LocalDamping, "local-damping")

std::string LocalDamping::summary() {
  return "velocity Verlet with Cundall's non-viscous local damping (F - alpha |F| sign(v)), for preparation and "
         "consolidation";
}

std::vector<ParameterSpec> LocalDamping::parameters() {
  return {ParameterSpec::real("damping", "1")
              .defaults_to(0.2)
              .at_least(0.0)
              .below(1.0)
              .described("alpha: the fraction of each force component removed when it drives the motion and added "
                         "when it opposes it (YADE's default 0.2; PFC uses 0.7 for static problems)")};
}

LocalDamping::LocalDamping(const ParameterSet& p) : damping_(p.real("damping")) {}

std::string LocalDamping::description() const {
  std::ostringstream s;
  s << "local-damping (damping " << damping_ << ")";
  return s.str();
}

namespace {

// sign(v) as -1, 0, +1: a particle at rest is not damped (its force is untouched).
inline double sign_of(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

// a[i] += s (f - alpha |f| sign(u)) c[i], with u = a[i] + lead f c[i] the velocity the
// force acts at (lead = 0: a itself; lead = s: the undamped full-step estimate).
inline void damped_kick(double* __restrict a, const double* __restrict f, const double* __restrict c, double s,
                        double lead, double alpha, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double u = a[i] + lead * f[i] * c[i];
    a[i] += s * (f[i] - alpha * std::fabs(f[i]) * sign_of(u)) * c[i];
  }
}

inline void drift(double* __restrict x, const double* __restrict v, double dt, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) x[i] += v[i] * dt;
}

// The kicks of particles [b, e).
void kick_all(Particles& p, double half_dt, double lead, double alpha, std::size_t b, std::size_t e) {
  const std::size_t n = e - b;
  const double* im = p.inv_mass.data() + b;
  const double* ii = p.inv_inertia.data() + b;
  damped_kick(p.velocity.x.data() + b, p.force.x.data() + b, im, half_dt, lead, alpha, n);
  damped_kick(p.velocity.y.data() + b, p.force.y.data() + b, im, half_dt, lead, alpha, n);
  damped_kick(p.velocity.z.data() + b, p.force.z.data() + b, im, half_dt, lead, alpha, n);
  damped_kick(p.angular_velocity.x.data() + b, p.torque.x.data() + b, ii, half_dt, lead, alpha, n);
  damped_kick(p.angular_velocity.y.data() + b, p.torque.y.data() + b, ii, half_dt, lead, alpha, n);
  damped_kick(p.angular_velocity.z.data() + b, p.torque.z.data() + b, ii, half_dt, lead, alpha, n);
}

}  // namespace

void LocalDamping::first_half(Particles& p, double dt, std::size_t b, std::size_t e) const {
  kick_all(p, 0.5 * dt, 0.0, damping_, b, e);
  const std::size_t n = e - b;
  drift(p.position.x.data() + b, p.velocity.x.data() + b, dt, n);
  drift(p.position.y.data() + b, p.velocity.y.data() + b, dt, n);
  drift(p.position.z.data() + b, p.velocity.z.data() + b, dt, n);
}

void LocalDamping::second_half(Particles& p, double dt, std::size_t b, std::size_t e) const {
  kick_all(p, 0.5 * dt, 0.5 * dt, damping_, b, e);
}

void LocalDamping::first_half(Particles& p, double dt) const { first_half(p, dt, 0, p.size()); }

void LocalDamping::second_half(Particles& p, double dt) const { second_half(p, dt, 0, p.size()); }

}  // namespace pendular::integrator
