#pragma once
// `pendular run`: a scene file with a list of stages, run to the end, writing into the
// output folder (DESIGN.md): timeseries.csv (a row every `output.sample_interval`
// steps), summary.json, config.resolved.yaml, ParaView snapshots, checkpoints, a log.
// `resume` continues from the last checkpoint and appends exactly the rows an
// uninterrupted run would have written.
#include <functional>
#include <string>
#include <vector>

#include "pendular/parameters.hpp"

namespace pendular {

struct ProgressInfo {
  std::string stage;
  int stage_index = 0, stage_count = 0;
  double stage_fraction = 0.0;    // of the current stage
  double overall_fraction = 0.0;  // of the whole run (stages weighted equally)
  double axial_strain = 0.0;
  double steps_per_s = 0.0;
  long step = 0;
};

struct RunOptions {
  std::string config;
  std::string out_dir = "out";
  std::vector<std::string> sets;  // --set path.to.key=value
  bool resume = false;
  // Validate only: read the config, build the scene (particles, models, bridge tables),
  // the stages and the statistics modules, print the resolved config to stdout and
  // write nothing. Any error is the one the run would have met at its start.
  bool check_only = false;
  std::function<void(const ProgressInfo&)> progress;  // called a few times per second at most
  // Stop after this many steps (tests of resume); 0: run to the end.
  long stop_after_steps = 0;
};

// The top-level sections `pendular run` adds to the engine's.
std::vector<std::string> run_sections();
// The `output:` table (sample, snapshot and checkpoint intervals), for `pendular plugins`.
std::vector<ParameterSpec> output_table();

// Runs; throws InputError for bad input, RunError for a failed run. Returns true if the
// run reached the end of its last stage (false when stopped by stop_after_steps).
bool run_scene(const RunOptions& options);

}  // namespace pendular
