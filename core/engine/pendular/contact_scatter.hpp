#pragma once
// What a chunk of particle contacts adds to its particles' force and torque sums, in
// structure-of-arrays form: for each contact, the force i gains and j loses (the
// contact force plus the bridge's, Eq. (1), along the normal) and the torque about each
// centre (DESIGN.md: the arms r_i + D/2 and r_j + D/2 along the normal). The engine
// then adds them to the buffers a contact at a time, in contact order. The scalar loop
// is the reference; the vector path (Google Highway, dispatched at run time) does the
// same operations in the same order, without contraction into fused multiply-adds, so
// it gives the same bits.
#include "pendular/simd.hpp"

namespace pendular {

// a x b, in the order every scalar loop of the force pass and the vector kernels use
// (their bits depend on it).
inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// One particle contact's sums, the scalar reference (contact_scatter_scalar and the
// engine's fused loop): `force` = fc + fw, what i gains and j loses; `ti` = (ai n) x fc
// and `tj` = (-aj n) x (-fc), the torques about each centre (the normal part of a
// force has no arm).
inline void contact_sums(const double nrm[3], const double fc[3], const double fw[3], double ai, double aj,
                         double force[3], double ti[3], double tj[3]) {
  const double arm_i[3] = {ai * nrm[0], ai * nrm[1], ai * nrm[2]};
  const double arm_j[3] = {-aj * nrm[0], -aj * nrm[1], -aj * nrm[2]};
  const double mfc[3] = {-fc[0], -fc[1], -fc[2]};
  cross(arm_i, fc, ti);
  cross(arm_j, mfc, tj);
  for (int a = 0; a < 3; ++a) force[a] = fc[a] + fw[a];
}

struct ContactScatterBatch {
  int size = 0;
  const double* n[3] = {nullptr, nullptr, nullptr};  // per contact: unit normal, i toward j
  const double* f[3] = {nullptr, nullptr, nullptr};  // the contact law's force on i
  const double* ai = nullptr;                        // arms: r_i + D/2, r_j + D/2
  const double* aj = nullptr;
  // Wet only (null: none): each contact's bridge force, a signed magnitude along n (0:
  // no bridge).
  const double* bridge_force = nullptr;
  double* force[3] = {nullptr, nullptr, nullptr};     // out: what i gains and j loses
  double* torque_i[3] = {nullptr, nullptr, nullptr};  // out: (ai n) x f
  double* torque_j[3] = {nullptr, nullptr, nullptr};  // out: (-aj n) x (-f)
};

// Every array must hold contact_scatter_padding entries past `size` (the vector path
// reads and writes whole registers; what it writes there is not meant to be kept).
constexpr int contact_scatter_padding = 16;

// A batch of bridges without a contact into force sums: bridge k adds f_k n_k (Eq. (1),
// along the line of centres, no torque) to the first three values of row i[k] of
// `buffer` (rows of `stride` >= 4 doubles, the force first; the engine's bridge sums
// have rows of four) and takes it from row j[k], in bridge order (i then j), as the
// scalar loop does. The vector path (Google Highway, 256-bit registers: AVX2 and
// AVX-512, measured on AVX-512; elsewhere it declines) adds a register of four to each
// row: the fourth value gains +0, which changes no value a sum row can hold (a row
// starts at +0 and only sums: it is never -0).
struct BridgeScatterBatch {
  int size = 0;
  const int* i = nullptr;
  const int* j = nullptr;
  const double* n[3] = {nullptr, nullptr, nullptr};  // unit normal, i toward j
  const double* force = nullptr;                     // signed magnitude along n
  double* buffer = nullptr;
  int stride = 0;  // doubles per row, at least 4
};

// The vector path reads whole groups of four: n and force must hold `size` rounded up
// to a multiple of bridge_scatter_padding entries (the lanes past `size` are not added).
constexpr int bridge_scatter_padding = 4;

void bridge_scatter_scalar(const BridgeScatterBatch& b);
bool bridge_scatter_vector(const BridgeScatterBatch& b, bool only_if_faster);
void bridge_scatter(const BridgeScatterBatch& b, SimdMode mode);

void contact_scatter_scalar(const ContactScatterBatch& b);
// The vector path; returns false (having done nothing) where only_if_faster and it was
// not measured faster on this instruction set.
bool contact_scatter_vector(const ContactScatterBatch& b, bool only_if_faster);
// By the scene's kernels.simd: off the scalar loop, auto the vector path where it pays,
// always the vector path.
void contact_scatter(const ContactScatterBatch& b, SimdMode mode);
bool contact_scatter_vector_pays();

}  // namespace pendular
