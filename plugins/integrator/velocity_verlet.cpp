#include "velocity_verlet.hpp"

#include <cstddef>

#include "pendular/registry.hpp"

namespace pendular::integrator {

PENDULAR_REGISTER_PLUGIN(Integrator, VelocityVerlet, "velocity-verlet")

std::string VelocityVerlet::summary() {
  return "velocity Verlet (kick-drift-kick), translation and rotation of spheres";
}

namespace {

// a[i] += s b[i] c[i] over n elements: one plain loop the compiler vectorises.
inline void kick(double* __restrict a, const double* __restrict b, const double* __restrict c, double s,
                 std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) a[i] += s * b[i] * c[i];
}

inline void drift(double* __restrict x, const double* __restrict v, double dt, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) x[i] += v[i] * dt;
}

// The kicks of particles [b, e).
void kick_all(Particles& p, double half_dt, std::size_t b, std::size_t e) {
  const std::size_t n = e - b;
  const double* im = p.inv_mass.data() + b;
  const double* ii = p.inv_inertia.data() + b;
  kick(p.velocity.x.data() + b, p.force.x.data() + b, im, half_dt, n);
  kick(p.velocity.y.data() + b, p.force.y.data() + b, im, half_dt, n);
  kick(p.velocity.z.data() + b, p.force.z.data() + b, im, half_dt, n);
  kick(p.angular_velocity.x.data() + b, p.torque.x.data() + b, ii, half_dt, n);
  kick(p.angular_velocity.y.data() + b, p.torque.y.data() + b, ii, half_dt, n);
  kick(p.angular_velocity.z.data() + b, p.torque.z.data() + b, ii, half_dt, n);
}

}  // namespace

void VelocityVerlet::first_half(Particles& p, double dt, std::size_t b, std::size_t e) const {
  kick_all(p, 0.5 * dt, b, e);
  const std::size_t n = e - b;
  drift(p.position.x.data() + b, p.velocity.x.data() + b, dt, n);
  drift(p.position.y.data() + b, p.velocity.y.data() + b, dt, n);
  drift(p.position.z.data() + b, p.velocity.z.data() + b, dt, n);
}

void VelocityVerlet::second_half(Particles& p, double dt, std::size_t b, std::size_t e) const {
  kick_all(p, 0.5 * dt, b, e);
}

void VelocityVerlet::first_half(Particles& p, double dt) const { first_half(p, dt, 0, p.size()); }

void VelocityVerlet::second_half(Particles& p, double dt) const { second_half(p, dt, 0, p.size()); }

}  // namespace pendular::integrator
