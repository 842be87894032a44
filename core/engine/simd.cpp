#include "pendular/simd.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <cstdint>
#include <stdexcept>

namespace pendular {

SimdMode parse_simd_mode(const std::string& name) {
  if (name == "off") return SimdMode::off;
  if (name == "auto") return SimdMode::automatic;
  if (name == "always") return SimdMode::always;
  throw std::invalid_argument("kernels.simd: '" + name + "' is not a mode; allowed: auto, off, always");
}

const char* simd_mode_name(SimdMode mode) {
  switch (mode) {
    case SimdMode::off: return "off";
    case SimdMode::automatic: return "auto";
    case SimdMode::always: return "always";
  }
  return "?";
}

std::string simd_target() {
  // Highway orders its targets best first, as the lowest bit: the dispatcher takes the
  // best one both compiled (HWY_TARGETS, the same default in every file of the build)
  // and supported by the processor.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  return usable ? hwy::TargetName(usable & -usable) : "none";
}

}  // namespace pendular
