#pragma once
// The vector kernels' instruction set. Kernels written with Google Highway (Debian's
// libhwy-dev; e.g. plugins/contact/hertz_mindlin_vector.cpp) are compiled once per
// instruction set and dispatched at run time to the best one the processor has; a
// scene turns them off with `kernels: {simd: off}` (SimulationOptions::simd), which
// runs the scalar reference loops instead.
#include <string>

namespace pendular {

// The instruction set Highway's dispatcher picks on this processor ("AVX3" = AVX-512,
// "AVX2", "SSE4", "SSSE3", ... "SCALAR": Highway's one-lane fallback).
std::string simd_target();

}  // namespace pendular
