// The per-contact forces and torques of a chunk (pendular/contact_scatter.hpp): the
// scalar reference loop and its vector path, compiled once per instruction set by
// Highway's foreach_target and dispatched at run time. The file is built without
// contraction into fused multiply-adds (core/CMakeLists.txt), so each lane rounds as
// the scalar loop does.
#include "pendular/contact_scatter.hpp"

#include <cstddef>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "contact_scatter.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace pendular {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Whether this instruction set's vector path is faster than the scalar loop (measured
// with bench/engine-ab.sh, whole steps, README): AVX2 and AVX-512. Known when compiling
// for the target: no CPU query per chunk.
constexpr bool kVectorPays =
#if HWY_ARCH_X86
    HWY_TARGET <= HWY_AVX2;
#else
    HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128;  // not measured: any real vector set
#endif

bool ScatterVectorPays() { return kVectorPays; }

// a x b as the scalar cross(): out0 = a1 b2 - a2 b1, and so on.
template <class V>
HWY_INLINE void Cross(const V a[3], const V b[3], V out[3]) {
  out[0] = hn::Sub(hn::Mul(a[1], b[2]), hn::Mul(a[2], b[1]));
  out[1] = hn::Sub(hn::Mul(a[2], b[0]), hn::Mul(a[0], b[2]));
  out[2] = hn::Sub(hn::Mul(a[0], b[1]), hn::Mul(a[1], b[0]));
}

bool ContactScatterBatchVector(const ContactScatterBatch& b, bool only_if_faster) {
  if (only_if_faster && !kVectorPays) return false;
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d);
  const V zero = hn::Zero(d);
  const std::size_t size = static_cast<std::size_t>(b.size);
  // Whole registers: the arrays are padded (lanes past the end are computed from
  // whatever they hold, and not meant to be kept).
  for (std::size_t k = 0; k < size; k += lanes) {
    V nrm[3], fc[3], fw[3];
    for (int a = 0; a < 3; ++a) {
      nrm[a] = hn::LoadU(d, b.n[a] + k);
      fc[a] = hn::LoadU(d, b.f[a] + k);
      fw[a] = zero;
    }
    if (b.bridge_force) {
      // fw = bridge_force * n (Eq. (1)).
      const V fb = hn::LoadU(d, b.bridge_force + k);
      for (int a = 0; a < 3; ++a) fw[a] = hn::Mul(fb, nrm[a]);
    }
    // arm_i = ai * n, arm_j = -aj * n; t_i = arm_i x fc, t_j = arm_j x (-fc).
    const V ai = hn::LoadU(d, b.ai + k), neg_aj = hn::Neg(hn::LoadU(d, b.aj + k));
    V arm_i[3], arm_j[3], mfc[3], ti[3], tj[3];
    for (int a = 0; a < 3; ++a) {
      arm_i[a] = hn::Mul(ai, nrm[a]);
      arm_j[a] = hn::Mul(neg_aj, nrm[a]);
      mfc[a] = hn::Neg(fc[a]);
    }
    Cross(arm_i, fc, ti);
    Cross(arm_j, mfc, tj);
    for (int a = 0; a < 3; ++a) {
      hn::StoreU(hn::Add(fc[a], fw[a]), d, b.force[a] + k);
      hn::StoreU(ti[a], d, b.torque_i[a] + k);
      hn::StoreU(tj[a], d, b.torque_j[a] + k);
    }
  }
  return true;
}

bool BridgeScatterBatchVector(const BridgeScatterBatch& b, bool only_if_faster) {
#if HWY_TARGET <= HWY_AVX2 && HWY_ARCH_X86
  (void)only_if_faster;
  // Four bridges at a time: their force vectors f n in lanes (one component a
  // register), turned into one register per bridge (fx fy fz 0) by a 4 x 4 transpose,
  // then one load, add and store per row in place of three of each.
  const hn::FixedTag<double, 4> d;
  using V = hn::Vec<decltype(d)>;
  const V zero = hn::Zero(d);
  const std::size_t size = static_cast<std::size_t>(b.size);
  const std::size_t stride = static_cast<std::size_t>(b.stride);
  double* const buf = b.buffer;
  for (std::size_t k = 0; k < size; k += 4) {
    const V f = hn::LoadU(d, b.force + k);
    const V fx = hn::Mul(f, hn::LoadU(d, b.n[0] + k));
    const V fy = hn::Mul(f, hn::LoadU(d, b.n[1] + k));
    const V fz = hn::Mul(f, hn::LoadU(d, b.n[2] + k));
    // Within each 128-bit half: (x0 y0 | x2 y2), (x1 y1 | x3 y3), (z0 0 | z2 0), (z1 0 | z3 0).
    const V xy02 = hn::InterleaveLower(d, fx, fy), xy13 = hn::InterleaveUpper(d, fx, fy);
    const V z02 = hn::InterleaveLower(d, fz, zero), z13 = hn::InterleaveUpper(d, fz, zero);
    V rec[4];
    rec[0] = hn::ConcatLowerLower(d, z02, xy02);
    rec[1] = hn::ConcatLowerLower(d, z13, xy13);
    rec[2] = hn::ConcatUpperUpper(d, z02, xy02);
    rec[3] = hn::ConcatUpperUpper(d, z13, xy13);
    const std::size_t m = size - k < 4 ? size - k : 4;
    for (std::size_t q = 0; q < m; ++q) {
      double* bi = buf + static_cast<std::size_t>(b.i[k + q]) * stride;
      double* bj = buf + static_cast<std::size_t>(b.j[k + q]) * stride;
      hn::StoreU(hn::Add(hn::LoadU(d, bi), rec[q]), d, bi);
      hn::StoreU(hn::Sub(hn::LoadU(d, bj), rec[q]), d, bj);
    }
  }
  return true;
#else
  (void)b;
  (void)only_if_faster;
  return false;  // no 256-bit registers: the scalar loop
#endif
}

}  // namespace HWY_NAMESPACE
}  // namespace pendular
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pendular {

void contact_scatter_scalar(const ContactScatterBatch& b) {
  for (int k = 0; k < b.size; ++k) {
    const double nrm[3] = {b.n[0][k], b.n[1][k], b.n[2][k]};
    const double fc[3] = {b.f[0][k], b.f[1][k], b.f[2][k]};
    double fw[3] = {0.0, 0.0, 0.0};
    if (b.bridge_force) {
      // Eq. (1): attractive, along the line of centres (0: no bridge).
      const double f = b.bridge_force[k];
      for (int a = 0; a < 3; ++a) fw[a] = f * nrm[a];
    }
    double force[3], ti[3], tj[3];
    contact_sums(nrm, fc, fw, b.ai[k], b.aj[k], force, ti, tj);
    for (int a = 0; a < 3; ++a) {
      b.force[a][k] = force[a];
      b.torque_i[a][k] = ti[a];
      b.torque_j[a][k] = tj[a];
    }
  }
}

void bridge_scatter_scalar(const BridgeScatterBatch& b) {
  const std::size_t stride = static_cast<std::size_t>(b.stride);
  for (int k = 0; k < b.size; ++k) {
    const double f = b.force[k];
    const double fw[3] = {f * b.n[0][k], f * b.n[1][k], f * b.n[2][k]};
    double* bi = b.buffer + static_cast<std::size_t>(b.i[k]) * stride;
    double* bj = b.buffer + static_cast<std::size_t>(b.j[k]) * stride;
    for (int a = 0; a < 3; ++a) {
      bi[a] += fw[a];
      bj[a] -= fw[a];
    }
  }
}

HWY_EXPORT(BridgeScatterBatchVector);

bool bridge_scatter_vector(const BridgeScatterBatch& b, bool only_if_faster) {
  return HWY_DYNAMIC_DISPATCH(BridgeScatterBatchVector)(b, only_if_faster);
}

void bridge_scatter(const BridgeScatterBatch& b, SimdMode mode) {
  if (mode == SimdMode::off || !bridge_scatter_vector(b, mode == SimdMode::automatic)) bridge_scatter_scalar(b);
}

HWY_EXPORT(ContactScatterBatchVector);
HWY_EXPORT(ScatterVectorPays);

// Through the dispatcher, which keeps its pick (hwy::SupportedTargets() runs CPUID at
// every call in Highway 1.0, a trap to the hypervisor in a VM).
bool contact_scatter_vector(const ContactScatterBatch& b, bool only_if_faster) {
  return HWY_DYNAMIC_DISPATCH(ContactScatterBatchVector)(b, only_if_faster);
}

bool contact_scatter_vector_pays() { return HWY_DYNAMIC_DISPATCH(ScatterVectorPays)(); }

void contact_scatter(const ContactScatterBatch& b, SimdMode mode) {
  if (mode == SimdMode::off || !contact_scatter_vector(b, mode == SimdMode::automatic)) contact_scatter_scalar(b);
}

}  // namespace pendular
#endif
