#pragma once
// The overlaps of a packing that Hertz-Mindlin is not meant for: it is a law for
// overlaps of a few per cent of the radius at most (the paper's samples stay below
// 1 %). One survey for whoever must say so: a data file as it is read, a radius
// expansion at its end.
#include <cstddef>
#include <numbers>

#include "pendular/particles.hpp"
#include "pendular/walls.hpp"

namespace pendular {

// Overlap / smaller radius (a wall: / the radius) above which an overlap is deep.
inline constexpr double kDeepOverlap = 0.05;

// A sphere's volume, 4/3 pi r^3 (inline: the per-step particle sums use it).
inline double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

struct DeepOverlaps {
  long pairs = 0;      // particle pairs overlapping deeply
  long particles = 0;  // particles in such pairs
  double worst_pair = 0.0;
  size_t pair_i = 0, pair_j = 0;  // the deepest pair (indices)
  long wall_overlaps = 0;  // particle-wall overlaps, one per wall a particle sinks into
  double worst_wall = 0.0;
  size_t wall_i = 0;  // the particle of the deepest one
  // Two centres at one point (no line of centres, no contact normal): the first pair.
  bool coincident = false;
  size_t coincident_i = 0, coincident_j = 0;
  long deep() const { return pairs + wall_overlaps; }
  double worst() const { return worst_pair > worst_wall ? worst_pair : worst_wall; }
};

// The deep overlaps of `p` with one another and, where `walls` is given and enabled,
// with its six planes.
DeepOverlaps deep_overlaps(const Particles& p, const WallBox* walls);

}  // namespace pendular
