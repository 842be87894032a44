#include "pendular/sample_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace pendular {

SampleSchedule::SampleSchedule(long interval, long shear_start_rows) : interval_(interval) {
  // k_i = interval^(i / n), i = 0 .. n-1: from the first step to just under one interval,
  // the same ratio between neighbours (duplicates of small k dropped).
  for (long i = 0; i < shear_start_rows; ++i) {
    const long k = std::lround(std::pow(static_cast<double>(interval), static_cast<double>(i) / static_cast<double>(shear_start_rows)));
    if (k >= 1 && k < interval && (early_.empty() || k > early_.back())) early_.push_back(k);
  }
}

bool SampleSchedule::due(long step, long stage_start_step, bool shearing) const {
  if (step % interval_ == 0) return true;
  return shearing && std::binary_search(early_.begin(), early_.end(), step - stage_start_step);
}

}  // namespace pendular
