#include "pendular/deep_overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pendular/neighbor_list.hpp"

namespace pendular {

DeepOverlaps deep_overlaps(const Particles& p, const WallBox* walls) {
  DeepOverlaps d;
  NeighborList list;
  list.configure(0.0, 0.0);
  list.build(p);
  const auto& off = list.offsets();
  const auto& nb = list.neighbors();
  std::vector<char> deep(p.size(), 0);
  for (size_t i = 0; i < p.size(); ++i)
    for (auto k = off[i]; k < off[i + 1]; ++k) {
      const size_t j = static_cast<size_t>(nb[k]);
      const double dx = p.position.x[j] - p.position.x[i], dy = p.position.y[j] - p.position.y[i],
                   dz = p.position.z[j] - p.position.z[i];
      if (dx == 0.0 && dy == 0.0 && dz == 0.0 && !d.coincident) {
        d.coincident = true;
        d.coincident_i = i;
        d.coincident_j = j;
      }
      const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      const double rel = overlap / std::min(p.radius[i], p.radius[j]);
      if (rel <= kDeepOverlap) continue;
      ++d.pairs;
      deep[i] = deep[j] = 1;
      if (rel > d.worst_pair) {
        d.worst_pair = rel;
        d.pair_i = i;
        d.pair_j = j;
      }
    }
  d.particles = std::count(deep.begin(), deep.end(), 1);
  if (!walls || !walls->enabled) return d;
  for (size_t i = 0; i < p.size(); ++i) {
    const double pos[3] = {p.position.x[i], p.position.y[i], p.position.z[i]};
    for (const Wall& w : walls->walls) {
      // The distance from the centre to the plane, toward the wall (as the force loop's).
      const double gap = (w.side > 0 ? 1.0 : -1.0) * (w.position - pos[w.axis]) - p.radius[i];
      const double rel = -gap / p.radius[i];
      if (rel <= kDeepOverlap) continue;
      ++d.wall_overlaps;
      if (rel > d.worst_wall) {
        d.worst_wall = rel;
        d.wall_i = i;
      }
    }
  }
  return d;
}

}  // namespace pendular
