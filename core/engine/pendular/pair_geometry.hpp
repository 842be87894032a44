#pragma once
// The geometry of a pair of spheres from the separation of their centres, d = x_j - x_i:
// the unit normal from i toward j and the gap D = |d| - (r_i + r_j) (DESIGN.md; D < 0 is
// an overlap). One function for every path of the force loop (contacts, bridges, the
// vector batch below), so that each gives the same bits.
#include <cmath>

#include "pendular/simd.hpp"

namespace pendular {

// d2 = |d|^2 as the caller computed it (the reach test's); returns the gap.
inline double pair_normal_and_gap(double dx, double dy, double dz, double d2, double sum_r, double nrm[3]) {
  const double dist = std::sqrt(d2);
  const double inv = 1.0 / dist;
  nrm[0] = dx * inv;
  nrm[1] = dy * inv;
  nrm[2] = dz * inv;
  return dist - sum_r;
}

// A batch of pairs' geometry, in place: d[a] holds the separation on entry and the unit
// normal on return, d2_gap the squared distance on entry and the gap on return. The
// vector path (Google Highway, dispatched at run time) does pair_normal_and_gap's
// operations in its order (a square root and a division are correctly rounded in every
// lane): the same bits as the scalar loop.
struct PairGeometryBatch {
  int size = 0;
  double* d[3] = {nullptr, nullptr, nullptr};
  double* d2_gap = nullptr;
  const double* sum_r = nullptr;  // r_i + r_j
};

// Every array must hold `size` rounded up to a multiple of pair_geometry_padding
// entries: the vector path reads and writes whole registers (what it writes past
// `size` is not meant to be kept).
constexpr int pair_geometry_padding = 8;

void pair_geometry_scalar(const PairGeometryBatch& b);
// The vector path; returns false (having done nothing) where only_if_faster and it was
// not measured faster on this instruction set.
bool pair_geometry_vector(const PairGeometryBatch& b, bool only_if_faster);
// By the scene's kernels.simd: off the scalar loop, auto the vector path where it pays,
// always the vector path.
void pair_geometry(const PairGeometryBatch& b, SimdMode mode);

}  // namespace pendular
