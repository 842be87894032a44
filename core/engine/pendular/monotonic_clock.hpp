#pragma once
// The engine's one clock for short intervals: microseconds of the steady clock, as a
// double (the thread team's adaptive waits and Simulation::time_phases).
#include <chrono>

namespace pendular {

inline double monotonic_us() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace pendular
