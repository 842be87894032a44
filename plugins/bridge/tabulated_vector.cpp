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
#include <type_traits>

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
// 5.47 ns per bridge, AVX-512 2.41 ns, AVX2 3.45 ns, SSE4 5.81 ns, the one-lane
// fallback 10.5 ns). Known when compiling for the target: no CPU query per batch.
constexpr bool kSeriesVectorPays =
#if HWY_ARCH_X86
    HWY_TARGET <= HWY_AVX2;  // AVX2, AVX-512 and its variants (better targets have lower bits)
#else
    HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128;  // not measured: any real vector set
#endif

bool SeriesVectorPays() { return kSeriesVectorPays; }

// The record's leading doubles, as the transposition loads them: the rupture distance,
// then the terms, contiguous (BridgePair's layout).
static_assert(std::is_standard_layout_v<BridgePair>);
static_assert(offsetof(BridgePair, series) == sizeof(double));
static_assert(alignof(BridgePair) % 64 == 0);

// v[0..L): L bridges' records, L consecutive doubles each (one per lane), into L
// vectors of one double for all L bridges each: v[f] = the f-th double of bridges
// 0..L-1 in lane order. log2(L) rounds of ConcatEven / ConcatOdd (on AVX-512 one
// two-source permute each): each round moves one bit of the field index into the
// vector index and one bit of the bridge index into the lane.
template <class D, class V>
HWY_INLINE void transpose(D d, V* v, std::size_t lanes) {
#if HWY_TARGET == HWY_SCALAR
  (void)d, (void)v, (void)lanes;  // one lane: nothing to move (and no ConcatEven here)
#else
  V next[8];
  for (std::size_t width = 1; width < lanes; width *= 2) {
    for (std::size_t p = 0; p < lanes / 2; ++p) {
      next[p] = hn::ConcatEven(d, v[2 * p + 1], v[2 * p]);
      next[lanes / 2 + p] = hn::ConcatOdd(d, v[2 * p + 1], v[2 * p]);
    }
    for (std::size_t p = 0; p < lanes; ++p) v[p] = next[p];
  }
#endif
}

// out[k]: pair k's series of `terms` terms at gaps[k]. Returns false, having done
// nothing, where only_if_faster and the vector path does not pay.
bool TabulatedSeriesBatch(const BridgePair* const* pairs, const double* gaps, double* out, int count, int terms,
                          bool only_if_faster) {
  if (only_if_faster && !kSeriesVectorPays) return false;
  // At most 8 lanes: 8 doubles are a record's cache line, and the transposition's
  // arrays are sized for it.
  const hn::CappedTag<double, 8> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d);
  // The record's doubles this reads: the rupture distance and the terms, in groups of
  // one register (the last group may reach into aux; BridgePair is 192 bytes).
  const std::size_t fields = 1 + static_cast<std::size_t>(terms);
  const std::size_t groups = (fields + lanes - 1) / lanes;
  constexpr std::size_t kFields = 24;  // 1 + 16 terms, rounded up to whole lines
  static_assert(sizeof(BridgePair) >= kFields * sizeof(double));
  HWY_ALIGN double tail[8];
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0), minus_one = hn::Set(d, -1.0);
  const std::size_t size = static_cast<std::size_t>(count);
  for (std::size_t k = 0; k < size; k += lanes) {
    const std::size_t n = std::min(lanes, size - k);
    // Each bridge's record is loaded a register at a time and transposed in
    // registers (storing values and loading them back as a vector would wait for
    // the stores to drain: measured slower than the scalar loop). Lanes past the
    // batch's end repeat its last bridge (finite values; their results are not
    // stored).
    V col[kFields];
    for (std::size_t g = 0; g < groups; ++g) {
      V rows[8];
      for (std::size_t l = 0; l < lanes; ++l) {
        const double* record = reinterpret_cast<const double*>(pairs[k + std::min(l, n - 1)]);
        rows[l] = hn::LoadU(d, record + g * lanes);
      }
      transpose(d, rows, lanes);
      for (std::size_t l = 0; l < lanes; ++l) col[g * lanes + l] = rows[l];
    }
    V g_raw;
    if (n == lanes) {
      g_raw = hn::LoadU(d, gaps + k);
    } else {
      for (std::size_t l = 0; l < lanes; ++l) tail[l] = gaps[k + std::min(l, n - 1)];
      g_raw = hn::Load(d, tail);
    }
    const V rd = col[0];
    // gap = std::max(gaps[k], 0.0): (gap < 0) ? 0 : gap.
    const V gap = hn::IfThenElse(hn::Lt(g_raw, zero), zero, g_raw);
    // u = gap > rupture ? -1 : sqrt(std::max(0.0, 1.0 - gap / rupture)), where
    // std::max(0.0, q) is (0 < q) ? q : 0.
    const V q = hn::Sub(one, hn::Div(gap, rd));
    const V root = hn::Sqrt(hn::IfThenElse(hn::Lt(zero, q), q, zero));
    const V u = hn::IfThenElse(hn::Gt(gap, rd), minus_one, root);
    // numerics::chebyshev_value: x = 2u - 1, Clenshaw's recurrence from the last term,
    // b0 = x2 * b1 + (c[m] - b2), then x * b1 + (c[0] - b2) (term m is field 1 + m).
    const V x = hn::Sub(hn::Mul(two, u), one);
    const V x2 = hn::Mul(two, x);
    V b1 = zero, b2 = zero;
    for (int m = terms - 1; m >= 1; --m) {
      const V b0 = hn::Add(hn::Mul(x2, b1), hn::Sub(col[1 + m], b2));
      b2 = b1;
      b1 = b0;
    }
    const V value = hn::Add(hn::Mul(x, b1), hn::Sub(col[1], b2));
    // out = u < 0 ? 0 : value.
    const V f = hn::IfThenElse(hn::Lt(u, zero), zero, value);
    // A partial last block goes through a whole-register copy on the stack, so that no
    // store leaves the batch's array (Highway 1.0's BlendedStore on SSE4 writes the
    // whole register).
    if (n == lanes) {
      hn::StoreU(f, d, out + k);
    } else {
      hn::Store(f, d, tail);
      for (std::size_t l = 0; l < n; ++l) out[k + l] = tail[l];
    }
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
