#pragma once
// summary.json of `pendular run`: the end of every stage and, for a run that shears,
// the peak and the critical state of its curve (from the rows' values at full
// precision, kept in the checkpoint: a resumed run's summary equals the
// uninterrupted run's).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pendular/checkpoint.hpp"
#include "pendular/measurements.hpp"
#include "pendular/simulation.hpp"

namespace pendular {

// The record of a stage's end in summary.json's "stages", from the measures `m` of
// the state after its last step.
nlohmann::json stage_end_record(const std::string& stage, const Simulation& sim, const StateMeasures& m,
                                double axial_strain);

struct RunSummaryInputs {
  std::string config;
  nlohmann::json stage_ends = nlohmann::json::array();
  std::vector<CurvePoint> curve;  // the last shearing stage's rows
  // That stage's index in the scene's stages (-1: no shearing stage).
  int shearing_stage = -1;
  double critical_window = 0.05;  // of axial strain
  // The shearing stage's ramp (Stage::ramp_strain): 0 where it started at the full rate.
  double shear_ramp_strain = 0.0;
  double wall_time_s = 0.0;
  // CPU time of this process (all threads): the cost on a shared machine, where wall
  // time also counts what other work took.
  double cpu_time_s = 0.0;
  // Both times are over every invocation of a resumed run; false where a checkpoint
  // from an older program did not record them (summary.json then says so).
  bool times_cover_whole_run = true;
};

// peak_q (the largest q of the curve), critical_q and critical_e (means over the last
// critical_window of axial strain), with the windows they were taken over.
nlohmann::json run_summary(const Simulation& sim, const RunSummaryInputs& in);

// Whether a dotted path (peak_q, stages.1.void_ratio, critical_window.samples) names a
// number that run_summary() and stage_end_record() may write: a study's metrics are
// checked against it when the study is read, not after every case has run.
bool summary_may_hold_number(const std::string& dotted_path);
// The numbers a summary may hold, for the refusal's sentence.
std::string summary_numbers_described();

}  // namespace pendular
