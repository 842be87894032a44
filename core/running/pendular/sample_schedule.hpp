#pragma once
// Which states get a row of timeseries.csv: every `output.sample_interval` steps of
// the run's clock, the state at the start of every stage and at the end of the last,
// and, in a shearing stage,
// `output.shear_start_rows` more rows log-spaced in steps (so in axial strain, the
// rate being constant) over the stage's first sample interval, where q rises
// steepest. The schedule depends on step numbers only: a resumed run writes the same
// rows as an uninterrupted one.
#include <vector>

namespace pendular {

class SampleSchedule {
 public:
  SampleSchedule(long interval, long shear_start_rows);
  // Whether the state after the step that brought the clock to `step` gets a row, in a
  // stage that began at `stage_start_step`.
  bool due(long step, long stage_start_step, bool shearing) const;
  // The steps into a shearing stage with an extra row, ascending, all < interval.
  const std::vector<long>& shear_start_steps() const { return early_; }

 private:
  long interval_;
  std::vector<long> early_;
};

}  // namespace pendular
