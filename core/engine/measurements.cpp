#include "pendular/measurements.hpp"

namespace pendular {

StateMeasures measure_state(const Simulation& sim) {
  StateMeasures m;
  const Particles& p = sim.particles();
  const WallBox& w = sim.walls();
  m.volume = w.volume();
  // The engine's sums of the state after its last step where they describe it (no
  // serial pass over the particles per step); else computed here.
  const ParticleSums sums =
      sim.particle_sums().step == sim.step_count() ? sim.particle_sums() : sim.sum_particles(0, p.size());
  m.solid_volume = sums.solid_volume;
  m.void_ratio = (m.volume - m.solid_volume) / m.solid_volume;
  for (int a = 0; a < 3; ++a) m.sigma[a] = w.boundary_stress(a);
  m.sigma_a = m.sigma[2];
  m.sigma_r = 0.5 * (m.sigma[0] + m.sigma[1]);
  m.p = (m.sigma_a + 2.0 * m.sigma_r) / 3.0;
  m.q = m.sigma_a - m.sigma_r;
  m.kinetic_energy = sums.kinetic_energy;
  const StepCounts& c = sim.counts();
  m.contacts = c.contacts;
  m.bridges = c.bridges;
  const double n = static_cast<double>(p.size());
  m.omega_s = 2.0 * static_cast<double>(c.contacts) / n;
  m.omega_w = 2.0 * static_cast<double>(c.bridges) / n;
  const double net = sums.net_force;
  const long all_contacts = c.contacts + c.wall_contacts;
  m.unbalanced_force_ratio =
      all_contacts > 0 && c.contact_force_sum > 0 ? (net / n) / (c.contact_force_sum / static_cast<double>(all_contacts)) : 0.0;
  return m;
}

}  // namespace pendular
