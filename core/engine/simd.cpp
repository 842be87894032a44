#include "pendular/simd.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

namespace pendular {

std::string simd_target() {
  // Highway orders its targets best first, as the lowest bit: the dispatcher takes the
  // best one both compiled (HWY_TARGETS, the same default in every file of the build)
  // and supported by the processor.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  return usable ? hwy::TargetName(usable & -usable) : "none";
}

}  // namespace pendular
