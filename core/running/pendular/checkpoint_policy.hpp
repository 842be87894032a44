#pragma once
// When `pendular run` writes checkpoint.bin in a stage: every
// `output.checkpoint_interval` steps and every `output.checkpoint_seconds` of wall
// time (either may be 0: off). Besides these, the runner writes one between stages
// and one when it stops (a signal, the test hook).
#include <chrono>

namespace pendular {

class CheckpointPolicy {
 public:
  CheckpointPolicy(long interval_steps, double interval_seconds)
      : steps_(interval_steps), seconds_(interval_seconds), last_(std::chrono::steady_clock::now()) {}
  bool due(long step) const {
    if (steps_ > 0 && step % steps_ == 0) return true;
    return seconds_ > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= seconds_;
  }
  void written() { last_ = std::chrono::steady_clock::now(); }

 private:
  long steps_;
  double seconds_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace pendular
