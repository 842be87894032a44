// A batch of pairs' normals and gaps (pendular/pair_geometry.hpp): the scalar reference
// loop and its vector path, compiled once per instruction set by Highway's
// foreach_target and dispatched at run time. Built without contraction into fused
// multiply-adds (core/CMakeLists.txt), like every kernel that must give the scalar bits.
#include "pendular/pair_geometry.hpp"

#include <cstddef>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pair_geometry.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace pendular {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Whether this instruction set's vector path is faster than the scalar loop (measured
// with bench/engine-ab.sh, whole wet steps, README): AVX2 and AVX-512, where the square
// roots and divisions of a register's lanes cost about what one scalar pair's do.
constexpr bool kVectorPays =
#if HWY_ARCH_X86
    HWY_TARGET <= HWY_AVX2;
#else
    HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128;  // not measured: any real vector set
#endif

bool GeometryVectorPays() { return kVectorPays; }

bool PairGeometryBatchVector(const PairGeometryBatch& b, bool only_if_faster) {
  if (only_if_faster && !kVectorPays) return false;
  // At most 8 lanes: the arrays are padded to pair_geometry_padding.
  const hn::CappedTag<double, pair_geometry_padding> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d);
  const V one = hn::Set(d, 1.0);
  const std::size_t size = static_cast<std::size_t>(b.size);
  for (std::size_t k = 0; k < size; k += lanes) {
    // pair_normal_and_gap, a register of pairs at a time.
    const V dist = hn::Sqrt(hn::LoadU(d, b.d2_gap + k));
    const V inv = hn::Div(one, dist);
    for (int a = 0; a < 3; ++a) hn::StoreU(hn::Mul(hn::LoadU(d, b.d[a] + k), inv), d, b.d[a] + k);
    hn::StoreU(hn::Sub(dist, hn::LoadU(d, b.sum_r + k)), d, b.d2_gap + k);
  }
  return true;
}

}  // namespace HWY_NAMESPACE
}  // namespace pendular
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pendular {

void pair_geometry_scalar(const PairGeometryBatch& b) {
  for (int k = 0; k < b.size; ++k) {
    double nrm[3];
    b.d2_gap[k] = pair_normal_and_gap(b.d[0][k], b.d[1][k], b.d[2][k], b.d2_gap[k], b.sum_r[k], nrm);
    for (int a = 0; a < 3; ++a) b.d[a][k] = nrm[a];
  }
}

HWY_EXPORT(PairGeometryBatchVector);
HWY_EXPORT(GeometryVectorPays);

// Through the dispatcher, which keeps its pick (hwy::SupportedTargets() runs CPUID at
// every call in Highway 1.0, a trap to the hypervisor in a VM).
bool pair_geometry_vector(const PairGeometryBatch& b, bool only_if_faster) {
  return HWY_DYNAMIC_DISPATCH(PairGeometryBatchVector)(b, only_if_faster);
}

void pair_geometry(const PairGeometryBatch& b, SimdMode mode) {
  if (mode == SimdMode::off || !pair_geometry_vector(b, mode == SimdMode::automatic)) pair_geometry_scalar(b);
}

}  // namespace pendular
#endif
