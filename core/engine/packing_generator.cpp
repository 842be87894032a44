#include "pendular/packing_generator.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <unordered_map>

#include "pendular/error.hpp"

namespace pendular {

std::vector<ParameterSpec> generator_parameters() {
  return {
      ParameterSpec::integer("count").defaults_to(10000.0).at_least(2).at_most(1e8).described("number of spheres"),
      // Grains from 1 nm to 10 m: the range a DEM of spheres in the pendular state
      // means; beyond it a cell index or a Rayleigh time step is no longer a number.
      ParameterSpec::real("diameter_min", "m").defaults_to(0.018e-3).at_least(1e-9).at_most(10).described(
          "smallest diameter of the uniform distribution (paper: 0.018 mm)"),
      ParameterSpec::real("diameter_max", "m").defaults_to(0.022e-3).at_least(1e-9).at_most(10).described(
          "largest diameter (paper: 0.022 mm)"),
      ParameterSpec::real("solid_fraction", "1")
          .defaults_to(0.5)
          .above(0)
          .below(0.74)
          .described("solid fraction at full size in the initial box (sets the box side)"),
      ParameterSpec::real("initial_scale", "1")
          .defaults_to(0.6)
          .above(0)
          .at_most(1)
          .described("radii at placement, as a fraction of the drawn radii (radius expansion grows them to 1)"),
      ParameterSpec::integer("seed").defaults_to(1.0).at_least(0).described("random seed"),
  };
}

// A run holds about 0.45 KB per particle at its start (measured on the 2-core VM:
// 42 MB at 80,000 particles, 90 MB for --check at 200,000) and more once contacts,
// bridges and their history fill the neighbour list; 2 KB per particle is the budget.
// A count above what the memory holds would be killed (or swap for hours) after
// minutes of packing generation, under --check too: refuse it at once.
void refuse_unaffordable_count(long long count, const InputLocation& where) {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return;  // unknown memory: the declared maximum holds
  const double memory = static_cast<double>(pages) * static_cast<double>(page);
  const auto limit = static_cast<long long>(memory / kRunBytesPerParticle);
  if (count <= limit) return;
  char gib[32];
  std::snprintf(gib, sizeof gib, "%.1f", memory / (1024.0 * 1024.0 * 1024.0));
  throw InputError(where.describe() + " = " + std::to_string(count) + " particles is more than this machine can hold (" +
                   gib + " GiB of memory, a run needs about 2 KB per particle); allowed: at most " +
                   std::to_string(limit) + " here.");
}

GeneratedPacking generate_packing(const ParameterSet& p, double density) {
  const long n = p.integer("count");
  const double dmin = p.real("diameter_min"), dmax = p.real("diameter_max");
  if (dmax < dmin)
    throw InputError("particles.generate.diameter_max = " + p.to_text("diameter_max") +
                     " m is below diameter_min = " + p.to_text("diameter_min") + " m; allowed: diameter_max >= diameter_min.");
  const double phi = p.real("solid_fraction"), scale = p.real("initial_scale");
  std::mt19937_64 rng(static_cast<std::uint64_t>(p.integer("seed")));
  std::uniform_real_distribution<double> ud(dmin, dmax), u01(0.0, 1.0);
  GeneratedPacking g;
  g.full_radius.resize(n);
  double volume = 0.0;
  for (long i = 0; i < n; ++i) {
    g.full_radius[i] = 0.5 * ud(rng);
    volume += 4.0 / 3.0 * std::numbers::pi * std::pow(g.full_radius[i], 3);
  }
  const double side = std::cbrt(volume / phi);
  for (int a = 0; a < 3; ++a) {
    g.lo[a] = 0.0;
    g.hi[a] = side;
  }
  // Placement on a hash grid of cells as wide as the largest reduced diameter.
  const double rmax = 0.5 * dmax * scale;
  const double cell = 2.0 * rmax;
  const int cells = std::max(1, static_cast<int>(side / cell));
  const double h = side / cells;
  std::unordered_map<long long, std::vector<int>> grid;
  auto key = [&](int a, int b, int c) { return (static_cast<long long>(a) * cells + b) * cells + c; };
  std::vector<double> xs, ys, zs, rs;
  const long max_tries = 2000;
  for (long i = 0; i < n; ++i) {
    const double r = g.full_radius[i] * scale;
    bool placed = false;
    for (long t = 0; t < max_tries && !placed; ++t) {
      const double x = r + (side - 2 * r) * u01(rng), y = r + (side - 2 * r) * u01(rng), z = r + (side - 2 * r) * u01(rng);
      const int cx = std::min(cells - 1, static_cast<int>(x / h)), cy = std::min(cells - 1, static_cast<int>(y / h)),
                cz = std::min(cells - 1, static_cast<int>(z / h));
      bool ok = true;
      for (int a = cx - 1; a <= cx + 1 && ok; ++a)
        for (int b = cy - 1; b <= cy + 1 && ok; ++b)
          for (int c = cz - 1; c <= cz + 1 && ok; ++c) {
            if (a < 0 || b < 0 || c < 0 || a >= cells || b >= cells || c >= cells) continue;
            auto it = grid.find(key(a, b, c));
            if (it == grid.end()) continue;
            for (int j : it->second) {
              const double dx = xs[j] - x, dy = ys[j] - y, dz = zs[j] - z, s = rs[j] + r;
              if (dx * dx + dy * dy + dz * dz < s * s) {
                ok = false;
                break;
              }
            }
          }
      if (!ok) continue;
      grid[key(cx, cy, cz)].push_back(static_cast<int>(xs.size()));
      xs.push_back(x);
      ys.push_back(y);
      zs.push_back(z);
      rs.push_back(r);
      placed = true;
    }
    if (!placed)
      throw InputError("particles.generate: sphere " + std::to_string(i + 1) + " of " + std::to_string(n) +
                       " could not be placed without overlap after " + std::to_string(max_tries) +
                       " tries; allowed: a smaller initial_scale or solid_fraction.");
  }
  for (long i = 0; i < n; ++i) g.particles.add(xs[i], ys[i], zs[i], rs[i], density, i + 1, 1);
  return g;
}

}  // namespace pendular
