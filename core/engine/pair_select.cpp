// select_in_reach (pendular/pair_select.hpp), compiled once per instruction set by
// Highway's foreach_target and dispatched at run time.
#include "pendular/pair_select.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "pair_select.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace pendular {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

std::size_t SelectInReach(const PairRow& row, std::int64_t* selected, unsigned char* touching) {
  const hn::ScalableTag<double> d;
  const hn::RebindToSigned<decltype(d)> di;  // int64 lanes: entry indices
  const hn::Rebind<std::int32_t, decltype(d)> d32;
  const std::int64_t lanes = static_cast<std::int64_t>(hn::Lanes(d));
  const auto xi = hn::Set(d, row.xi), yi = hn::Set(d, row.yi), zi = hn::Set(d, row.zi), ri = hn::Set(d, row.ri);
  const auto iota = hn::Iota(di, 0);
  std::size_t count = 0;
  for (std::int64_t e = row.begin; e < row.end; e += lanes) {
    const std::int64_t left = row.end - e;
    const bool full = left >= lanes;
    const auto valid = hn::FirstN(d, static_cast<std::size_t>(left));
    // Lanes past the row's end load index 0 (a valid particle) and are masked off.
    const auto j32 = full ? hn::LoadU(d32, row.neighbors + e)
                          : hn::MaskedLoad(hn::FirstN(d32, static_cast<std::size_t>(left)), d32, row.neighbors + e);
    const auto j = hn::PromoteTo(di, j32);
    // The scalar test's order: dx = x_j - x_i, d2 = (dx^2 + dy^2) + dz^2, reach =
    // (ri + rj) + extra.
    const auto dx = hn::Sub(hn::GatherIndex(d, row.x, j), xi);
    const auto dy = hn::Sub(hn::GatherIndex(d, row.y, j), yi);
    const auto dz = hn::Sub(hn::GatherIndex(d, row.z, j), zi);
    const auto d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
    auto reach = hn::Add(ri, hn::GatherIndex(d, row.radius, j));
    if (row.extra_reach)
      reach = hn::Add(reach, full ? hn::LoadU(d, row.extra_reach + e) : hn::MaskedLoad(valid, d, row.extra_reach + e));
    const auto in_reach = hn::AndNot(hn::Ge(d2, hn::Mul(reach, reach)), valid);
    if (touching) {
      std::uint8_t bits[32] = {};
      hn::StoreMaskBits(d, in_reach, bits);
      const std::int64_t n = full ? lanes : left;
      for (std::int64_t l = 0; l < n; ++l) touching[e + l] &= static_cast<unsigned char>((bits[l >> 3] >> (l & 7)) & 1);
    }
    count += hn::CompressStore(hn::Add(iota, hn::Set(di, e)), hn::RebindMask(di, in_reach), di, selected + count);
  }
  return count;
}

}  // namespace HWY_NAMESPACE
}  // namespace pendular
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace pendular {

HWY_EXPORT(SelectInReach);

std::size_t select_in_reach(const PairRow& row, std::int64_t* selected, unsigned char* touching) {
  return HWY_DYNAMIC_DISPATCH(SelectInReach)(row, selected, touching);
}

std::string simd_target() {
  // Highway orders its targets best first, as the lowest bit: the dispatcher takes the
  // best one both compiled here and supported by the processor.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  return usable ? hwy::TargetName(usable & -usable) : "none";
}

}  // namespace pendular
#endif
