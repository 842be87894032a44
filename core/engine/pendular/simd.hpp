#pragma once
// The vector kernels' instruction set. Kernels written with Google Highway (Debian's
// libhwy-dev; e.g. plugins/contact/hertz_mindlin_vector.cpp) are compiled once per
// instruction set and dispatched at run time to the best one the processor has; a
// scene chooses with `kernels: {simd: auto | off | always}` (SimulationOptions::simd);
// off runs the scalar reference loops instead.
#include <string>

namespace pendular {

// How the force loop runs its kernels (the scene's kernels.simd).
enum class SimdMode : unsigned char {
  off,        // "off": the scalar reference loops
  automatic,  // "auto": a kernel's vector path where it was measured faster than its scalar loop on
              // the instruction set present (hertz-mindlin: SSE4, AVX2, AVX-512; tabulated and the
              // engine's contact scatter: AVX2, AVX-512)
  always,     // "always": the vector paths on whatever instruction set is best here (tests, benchmarks)
};
SimdMode parse_simd_mode(const std::string& name);  // "off", "auto", "always"; else std::invalid_argument
const char* simd_mode_name(SimdMode mode);

// The instruction set Highway's dispatcher picks on this processor ("AVX3" = AVX-512,
// "AVX2", "SSE4", "SSSE3", ... "SCALAR": Highway's one-lane fallback).
std::string simd_target();

}  // namespace pendular
