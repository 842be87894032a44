#pragma once
// The engine tests' busy scene: a dense, frictional, moving cluster with frictional
// walls pressing in, dry or wet (tests of re-sorting and of the vector kernels).
#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pendular/particles.hpp"
#include "pendular/simulation.hpp"
#include "sim_helpers.hpp"

namespace test_support {

using namespace pendular;

inline constexpr double R = 1e-5, RHO = 2500.0;

// A dense, moving, frictional cluster of 216 spheres in shuffled memory order (so that
// the first re-sort moves nearly every particle), with frictional walls pressing in.
inline Particles shuffled_cluster() {
  Particles p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double spacing = 1.996 * R;
  std::vector<int> slots(216);
  for (int k = 0; k < 216; ++k) slots[k] = k;
  std::shuffle(slots.begin(), slots.end(), rng);
  for (int n = 0; n < 216; ++n) {
    const int k = slots[n];
    const int a = k % 6, b = (k / 6) % 6, c = k / 36;
    p.add(a * spacing + 0.002 * R * u(rng), b * spacing + 0.002 * R * u(rng), c * spacing + 0.002 * R * u(rng),
          R * (1.0 + 0.01 * u(rng)), RHO, 1000 + 7 * k);
    p.velocity.x[n] = 0.05 * u(rng);
    p.velocity.y[n] = 0.05 * u(rng);
    p.velocity.z[n] = 0.05 * u(rng);
    p.angular_velocity.x[n] = 0.05 / R * u(rng);
    p.angular_velocity.y[n] = 0.05 / R * u(rng);
    p.angular_velocity.z[n] = 0.05 / R * u(rng);
  }
  p.full_radius = p.radius;
  for (double& r : p.full_radius) r *= 1.25;
  return p;
}

// Re-sorted every resort_interval steps whatever the order's disorder (the tests of
// what a re-sort carries; resort_disorder > 0 for the engine's default rule).
inline std::unique_ptr<Simulation> make_cluster(long resort_interval, int threads, const std::string& bridge,
                                                SimdMode simd = SimdMode::automatic, double resort_disorder = 0.0) {
  SceneSpec s;
  s.material.friction = 0.5;
  s.bridge = bridge;
  s.walls = true;
  for (int a = 0; a < 3; ++a) {
    s.lo[a] = -0.995 * R;
    s.hi[a] = 5 * 1.996 * R + 0.995 * R;
  }
  s.options.time_step = 0.2 * rayleigh_time_step(s.material, 0.99 * R);
  s.options.threads = threads;
  s.options.skin = 0.01 * R;
  s.options.wall_friction = 0.3;
  s.options.resort_interval = resort_interval;
  s.options.resort_disorder = resort_disorder;
  s.options.simd = simd;
  auto sim = make_simulation(shuffled_cluster(), s);
  sim->walls().upper(2).velocity = -0.02;
  return sim;
}

}  // namespace test_support
