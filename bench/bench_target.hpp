#pragma once
// BENCH_TARGET=AVX2 (or AVX3, SSE4, SCALAR, ...): a benchmark's vector kernels on that
// instruction set instead of the best one present (Highway's test hook), to measure
// each instruction set on one machine.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <hwy/highway.h>
#include <hwy/targets.h>

namespace bench_support {

// False (having said why) where BENCH_TARGET names a set not compiled in or not
// supported here.
inline bool apply_bench_target() {
  const char* want = std::getenv("BENCH_TARGET");
  if (!want) return true;
  for (std::int64_t t : hwy::SupportedAndGeneratedTargets())
    if (std::string(hwy::TargetName(t)) == want) {
      hwy::SetSupportedTargetsForTest(t);
      return true;
    }
  std::fprintf(stderr, "BENCH_TARGET=%s: not compiled in or not supported here\n", want);
  return false;
}

}  // namespace bench_support
