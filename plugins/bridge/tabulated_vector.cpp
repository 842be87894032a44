// TabulatedBridge::vector_force_batch: the per-pair series (tabulated.cpp's
// series_batch) for several bridges at a time in vector registers. Compiled once per
// instruction set by Highway's foreach_target and dispatched at run time to the best
// one present.
//
// Every operation is the scalar one, in the same order (the comments name the scalar
// lines), and the file is built without contraction into fused multiply-adds, so each
// lane rounds exactly as the scalar loop does: the same bits. The scalar branches
// become selections (a lane beyond its rupture distance evaluates the series at
// u = -1, finite, and keeps 0).
#include <algorithm>
#include <cstddef>

#include "bridge/tabulated.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bridge/tabulated_vector.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace pendular::bridge {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Whether this instruction set's vector path is faster than the scalar loop (measured,
// bench/contact_kernels.cpp, BM_TabulatedSeriesBatch, 64 bridges at 20 kPa: scalar
// 5.5 ns per bridge, AVX-512 and AVX2 4.3 ns, SSE4 6.6 ns). Known when compiling for
// the target: no CPU query per batch.
constexpr bool kSeriesVectorPays =
#if HWY_ARCH_X86
    HWY_TARGET <= HWY_AVX2;  // AVX2, AVX-512 and its variants (better targets have lower bits)
#else
    HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128;  // not measured: any real vector set
#endif

bool SeriesVectorPays() { return kSeriesVectorPays; }

// out[k]: pair k's series of `terms` terms at gaps[k]. Returns false, having done
// nothing, where only_if_faster and the vector path does not pay.
bool TabulatedSeriesBatch(const BridgePair* const* pairs, const double* gaps, double* out, int count, int terms,
                          bool only_if_faster) {
  if (only_if_faster && !kSeriesVectorPays) return false;
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d);
  // The batch in blocks of up to 64 bridges. Each bridge's rupture distance and terms
  // lie in its own record (the first cache line holds the distance and seven terms):
  // first the whole block is transposed into arrays (a term's values for successive
  // bridges side by side), then the vector pass reads them. Two passes, not one per
  // register: a vector load of values stored a moment before would wait for the
  // stores to drain (no forwarding from several stores into one load), and measured
  // slower than the scalar loop.
  constexpr std::size_t kBlock = 64;
  constexpr int kTerms = BridgePair::series_capacity;
  HWY_ALIGN double rupture[kBlock], gap_in[kBlock], coef[kTerms][kBlock], result[kBlock];
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0), minus_one = hn::Set(d, -1.0);
  const std::size_t size = static_cast<std::size_t>(count);
  for (std::size_t b = 0; b < size; b += kBlock) {
    const std::size_t m_block = std::min(kBlock, size - b);
    // Rounded up to whole registers; the lanes past the batch's end repeat its last
    // bridge (finite values; their results are not stored).
    const std::size_t padded = (m_block + lanes - 1) / lanes * lanes;
    for (std::size_t l = 0; l < padded; ++l) {
      const std::size_t src = b + std::min(l, m_block - 1);
      const BridgePair& p = *pairs[src];
      rupture[l] = p.rupture_distance;
      gap_in[l] = gaps[src];
      for (int m = 0; m < terms; ++m) coef[m][l] = p.series[m];
    }
    for (std::size_t k = 0; k < padded; k += lanes) {
      const V rd = hn::Load(d, rupture + k);
      const V g_raw = hn::Load(d, gap_in + k);
      // gap = std::max(gaps[k], 0.0): (gap < 0) ? 0 : gap.
      const V gap = hn::IfThenElse(hn::Lt(g_raw, zero), zero, g_raw);
      // u = gap > rupture ? -1 : sqrt(std::max(0.0, 1.0 - gap / rupture)), where
      // std::max(0.0, q) is (0 < q) ? q : 0.
      const V q = hn::Sub(one, hn::Div(gap, rd));
      const V root = hn::Sqrt(hn::IfThenElse(hn::Lt(zero, q), q, zero));
      const V u = hn::IfThenElse(hn::Gt(gap, rd), minus_one, root);
      // numerics::chebyshev_value: x = 2u - 1, Clenshaw's recurrence from the last
      // term, b0 = x2 * b1 - b2 + c[m], then x * b1 - b2 + c[0].
      const V x = hn::Sub(hn::Mul(two, u), one);
      const V x2 = hn::Mul(two, x);
      V b1 = zero, b2 = zero;
      for (int m = terms - 1; m >= 1; --m) {
        const V b0 = hn::Add(hn::Sub(hn::Mul(x2, b1), b2), hn::Load(d, coef[m] + k));
        b2 = b1;
        b1 = b0;
      }
      const V value = hn::Add(hn::Sub(hn::Mul(x, b1), b2), hn::Load(d, coef[0] + k));
      // out = u < 0 ? 0 : value.
      hn::Store(hn::IfThenElse(hn::Lt(u, zero), zero, value), d, result + k);
    }
    // Through the block's array, so that no store leaves the batch's (Highway 1.0's
    // BlendedStore on SSE4 writes the whole register).
    for (std::size_t l = 0; l < m_block; ++l) out[b + l] = result[l];
  }
  return true;
}

}  // namespace HWY_NAMESPACE
}  // namespace pendular::bridge
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pendular::bridge {

HWY_EXPORT(TabulatedSeriesBatch);

HWY_EXPORT(SeriesVectorPays);

// Both through the dispatcher, which keeps its pick (hwy::SupportedTargets() runs
// CPUID at every call in Highway 1.0, a trap to the hypervisor in a VM).
bool TabulatedBridge::series_vector_pays() { return HWY_DYNAMIC_DISPATCH(SeriesVectorPays)(); }

bool TabulatedBridge::vector_force_batch(const BridgePair* const* pairs, const double* gaps, double* out, int count,
                                         SimdMode simd) const {
  // Only where the scalar batch runs the series (series_batch: 6 to 16 terms).
  if (simd == SimdMode::off || series_terms_ < 6 || series_terms_ > BridgePair::series_capacity) return false;
  return HWY_DYNAMIC_DISPATCH(TabulatedSeriesBatch)(pairs, gaps, out, count, series_terms_,
                                                    simd == SimdMode::automatic);
}

}  // namespace pendular::bridge
#endif
