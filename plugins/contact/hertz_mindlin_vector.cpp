// HertzMindlin::vector_batch: HertzMindlin::force() and tangential_with_history() for
// several contacts at a time in vector registers. Compiled once per instruction set
// by Highway's foreach_target and dispatched at run time to the best one present.
//
// Every operation is the scalar one, in the same order (the comments name the scalar
// lines), and the file is built without contraction into fused multiply-adds, so each
// lane rounds exactly as the scalar law does. The scalar law's branches become
// selections: both sides are computed and the lane keeps its own (a side a lane does
// not take may hold an infinity or a NaN; it is never kept).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "contact/hertz_mindlin.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "contact/hertz_mindlin_vector.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace pendular::contact {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Whether this instruction set's vector path is faster than the scalar loop (measured,
// bench/contact_kernels.cpp, since the constants are gathered a block at a time):
// AVX-512 3.2x, AVX2 2.2x, SSE4 1.3x per contact; not SSSE3 or the one-lane fallback
// (0.7x). Known when compiling for the target: no CPU query per batch.
constexpr bool kVectorPays =
#if HWY_ARCH_X86
    HWY_TARGET <= HWY_SSE4;  // SSE4, AVX2, AVX-512 and its variants (better targets have lower bits)
#else
    HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128;  // not measured: any real vector set
#endif

bool VectorPays() { return kVectorPays; }

// e_star, g_star, ratio_t: the law's material values (HertzMindlin::force()). Returns
// false, having done nothing, where only_if_faster and the vector path does not pay.
bool HertzMindlinBatch(const ContactBatch& b, double e_star, double g_star, double ratio_t, bool only_if_faster) {
  if (only_if_faster && !kVectorPays) return false;
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d);
  constexpr std::size_t kMax = 64;  // lanes of the widest vector Highway knows (SVE 2048 bits: 32)
  // The batch in blocks of kBlock contacts (the engine's chunks are 64), at least one
  // register of the widest vector each.
  constexpr std::size_t kBlock = 64;
  static_assert(kBlock >= kMax);
  HWY_ALIGN double r_eff[kBlock], damping[kBlock], friction[kBlock];
  HWY_ALIGN double spring[3][kBlock];
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), dt = hn::Set(d, b.dt);
  // The scalar law's 4.0 / 3.0 * e_eff and 8.0 * g_eff, rounded as there.
  const V kn_per_sq = hn::Set(d, 4.0 / 3.0 * e_star), kt_per_sq = hn::Set(d, 8.0 * g_star), ratio = hn::Set(d, ratio_t);
  const std::size_t size = static_cast<std::size_t>(b.size);
  for (std::size_t b0 = 0; b0 < size; b0 += kBlock) {
    const std::size_t block = std::min(kBlock, size - b0);
    // Each contact's block of constants and its spring lie elsewhere: gathered for the
    // whole block first, then read by the vector pass. (Gathered just before each
    // register's load, the load waited for the scalar stores to drain: no forwarding
    // from several stores into one load.) Lanes past the batch's end repeat its last
    // contact (finite values; their results are not stored).
    const std::size_t padded = (block + lanes - 1) / lanes * lanes;
    for (std::size_t l = 0; l < padded; ++l) {
      const std::size_t src = b0 + std::min(l, block - 1);
      HertzPairBlock pc;
      std::memcpy(static_cast<void*>(&pc), b.constants[src], sizeof pc);
      r_eff[l] = pc.r_eff;
      damping[l] = pc.damping;
      friction[l] = pc.friction;
      const double* xi = b.history[src];
      for (int a = 0; a < 3; ++a) spring[a][l] = xi[a];
    }
    for (std::size_t kb = 0; kb < block; kb += lanes) {
      const std::size_t k = b0 + kb;  // the contact in the batch
      const std::size_t n = std::min(lanes, block - kb);
      // A batch's last block may be partial: its inputs and outputs go through a
      // whole-register copy on the stack, so that no access leaves the batch's arrays.
      // (Highway 1.0's MaskedLoad and BlendedStore on SSE4 load or store the whole
      // register: AddressSanitizer caught the read past the end.)
      const bool full = n == lanes;
      auto load = [&](const double* p) {
        if (full) return hn::LoadU(d, p + k);
        HWY_ALIGN double tail[kMax] = {};
        for (std::size_t l = 0; l < n; ++l) tail[l] = p[k + l];
        return hn::Load(d, tail);
      };
      const V dd = load(b.overlap);
      const V nv[3] = {load(b.n[0]), load(b.n[1]), load(b.n[2])};
      const V v[3] = {load(b.v_rel[0]), load(b.v_rel[1]), load(b.v_rel[2])};
      V xi[3] = {hn::Load(d, spring[0] + kb), hn::Load(d, spring[1] + kb), hn::Load(d, spring[2] + kb)};

      // HertzMindlin::force().
      const V sq = hn::Sqrt(hn::Mul(hn::Load(d, r_eff + kb), dd));                     // sqrt(R* delta)
      const V q = hn::Sqrt(sq);                                                         // (R* delta)^(1/4)
      const V kn = hn::Mul(kn_per_sq, sq);                                              // (4/3 E*) sq
      const V kt = hn::Mul(kt_per_sq, sq);                                              // (8 G*) sq
      const V gamma_n = hn::Mul(hn::Load(d, damping + kb), q);
      const V gamma_t = hn::Mul(gamma_n, ratio);
      auto dot = [](const V* a, const V* c) {
        return hn::Add(hn::Add(hn::Mul(a[0], c[0]), hn::Mul(a[1], c[1])), hn::Mul(a[2], c[2]));
      };
      const V vn = dot(v, nv);
      const V fn = hn::Add(hn::Mul(kn, dd), hn::Mul(gamma_n, vn));

      // tangential_with_history().
      const V vt[3] = {hn::Sub(v[0], hn::Mul(vn, nv[0])), hn::Sub(v[1], hn::Mul(vn, nv[1])),
                       hn::Sub(v[2], hn::Mul(vn, nv[2]))};
      // 1. Into the current tangent plane, magnitude kept (where xn != 0).
      const V xn = dot(xi, nv);
      const auto turned = hn::Ne(xn, zero);
      const V before = dot(xi, xi);
      const V proj[3] = {hn::Sub(xi[0], hn::Mul(xn, nv[0])), hn::Sub(xi[1], hn::Mul(xn, nv[1])),
                         hn::Sub(xi[2], hn::Mul(xn, nv[2]))};
      const V after = dot(proj, proj);
      const V r = hn::IfThenElse(hn::Gt(before, zero), hn::Div(hn::Mul(xn, xn), before), one);
      const V series = hn::Add(one, hn::Mul(r, hn::Add(hn::Set(d, 0.5), hn::Mul(hn::Set(d, 0.375), r))));
      const V root = hn::IfThenElse(hn::Gt(after, zero), hn::Sqrt(hn::Div(before, after)), zero);
      const V s = hn::IfThenElse(hn::Lt(r, hn::Set(d, 1e-6)), series, root);
      // 2.-3. Spring increment and trial force.
      V ft[3];
      const V minus_kt = hn::Neg(kt);
      for (int a = 0; a < 3; ++a) {
        xi[a] = hn::IfThenElse(turned, hn::Mul(proj[a], s), xi[a]);
        xi[a] = hn::Add(xi[a], hn::Mul(vt[a], dt));
        ft[a] = hn::Sub(hn::Mul(minus_kt, xi[a]), hn::Mul(gamma_t, vt[a]));
      }
      // 4. Coulomb limit; the spring carries the limited force.
      const V limit = hn::Mul(hn::Load(d, friction + kb), hn::Abs(fn));
      const V f2 = dot(ft, ft);
      const auto sliding = hn::Gt(f2, hn::Mul(limit, limit));
      const V scale = hn::Div(limit, hn::Sqrt(f2));
      const auto stiff = hn::Gt(kt, zero);
      for (int a = 0; a < 3; ++a) {
        ft[a] = hn::IfThenElse(sliding, hn::Mul(ft[a], scale), ft[a]);
        xi[a] = hn::IfThenElse(sliding, hn::IfThenElse(stiff, hn::Div(hn::Neg(ft[a]), kt), zero), xi[a]);
      }

      // out.fn = fn; out.f = -fn n + ft.
      const V minus_fn = hn::Neg(fn);
      auto store = [&](V x, double* p) {
        if (full) {
          hn::StoreU(x, d, p + k);
          return;
        }
        HWY_ALIGN double tail[kMax];
        hn::Store(x, d, tail);
        for (std::size_t l = 0; l < n; ++l) p[k + l] = tail[l];
      };
      store(fn, b.fn);
      for (int a = 0; a < 3; ++a) {
        store(hn::Add(hn::Mul(minus_fn, nv[a]), ft[a]), b.f[a]);
        hn::Store(xi[a], d, spring[a] + kb);
      }
    }
    // The springs back into each contact's history.
    for (std::size_t l = 0; l < block; ++l) {
      double* out = b.history[b0 + l];
      for (int a = 0; a < 3; ++a) out[a] = spring[a][l];
    }
  }
  return true;
}

}  // namespace HWY_NAMESPACE
}  // namespace pendular::contact
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pendular::contact {

HWY_EXPORT(HertzMindlinBatch);

HWY_EXPORT(VectorPays);

// Both through the dispatcher, which keeps its pick: hwy::SupportedTargets() (Highway
// 1.0) runs CPUID at every call, a trap to the hypervisor in a VM (measured: asking it
// per batch made whole steps 5x slower).
bool HertzMindlin::vector_pays() { return HWY_DYNAMIC_DISPATCH(VectorPays)(); }

bool HertzMindlin::vector_batch(const ContactBatch& b) const {
  return HWY_DYNAMIC_DISPATCH(HertzMindlinBatch)(b, e_star_, g_star_, ratio_t_, b.simd == SimdMode::automatic);
}

}  // namespace pendular::contact
#endif
