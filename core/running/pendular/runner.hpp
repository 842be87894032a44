#pragma once
// `pendular run`: a scene file with a list of stages, run to the end, writing into the
// output folder (DESIGN.md): timeseries.csv (a row at the start of every stage after
// the first, every `output.sample_interval` steps, and log-spaced rows at the start
// of shearing), summary.json (only once the run is finished), config.resolved.yaml
// (at the start), ParaView snapshots, checkpoints, a log.
//
// The pieces: output_directory (lock, refusal, --force), timeseries_writer,
// sample_schedule, checkpoint_policy, snapshot_writer, run_summary, run_signals.
//
// The output folder is locked for one process. A fresh run refuses a folder holding a
// finished or an interrupted run (--force clears that run's outputs first); `resume`
// continues from the last checkpoint and appends exactly the rows an uninterrupted
// run would have written, and its summary.json is the uninterrupted run's (wall
// times aside). A resume of a finished run does nothing (RunEnd::already_finished).
#include <functional>
#include <string>
#include <vector>

#include "pendular/parameters.hpp"

namespace pendular {

struct ProgressInfo {
  std::string stage;
  int stage_index = 0, stage_count = 0;
  double stage_fraction = 0.0;    // of the current stage, the largest reached (never goes back)
  double overall_fraction = 0.0;  // of the whole run (stages weighted equally)
  bool stage_fraction_exact = true;  // false: an estimate (a servo stage); the ETA then comes from:
  long stage_steps_left = -1;        // the most steps the stage may still take (its budget); -1: none
  double axial_strain = 0.0;
  double steps_per_s = 0.0;
  long step = 0;
};

struct RunOptions {
  std::string config;
  std::string out_dir = "out";
  std::vector<std::string> sets;  // --set path.to.key=value
  bool resume = false;
  // Delete the outputs of a run already in out_dir (finished or interrupted), then
  // run; other files there (inputs) stay.
  bool force = false;
  // Validate only: read the config, build the scene (particles, models, bridge tables),
  // the stages and the statistics modules, check the output folder (and with `resume`
  // the checkpoint: present, intact, of this configuration), print the resolved
  // config to stdout and write nothing. Any error is the one the run would meet at
  // its start.
  bool check_only = false;
  std::function<void(const ProgressInfo&)> progress;  // called a few times per second at most
  // Test hooks (resume at every kind of boundary): stop as if killed right after the
  // checkpoint of the step that brings this invocation's steps to this many (before
  // any stage-end work), or right after the checkpoint between stages once this many
  // stages have ended in this invocation. 0: off.
  long stop_after_steps = 0;
  int stop_after_stages = 0;
};

enum class RunEnd {
  finished,          // the last stage ended; summary.json written
  already_finished,  // `resume` of a finished run: nothing done
  stopped,           // a test hook stopped it; checkpoint written
  interrupted,       // SIGTERM or SIGINT (run_signals.hpp); checkpoint written
};

struct RunResult {
  RunEnd end = RunEnd::finished;
  int signal = 0;  // interrupted: the signal
  long step = 0;   // the step the run ended or stopped at
  // Whether the run is finished (now or before); implicit, so that code written for the
  // earlier `bool run_scene()` keeps compiling.
  operator bool() const { return end == RunEnd::finished || end == RunEnd::already_finished; }
};

// The top-level sections `pendular run` adds to the engine's.
std::vector<std::string> run_sections();
// The `output:` table (sample, snapshot and checkpoint intervals), for `pendular plugins`.
std::vector<ParameterSpec> output_table();

// Runs; throws InputError for bad input (a refused output folder included), RunError
// for a failed run (a write error of the log, the CSV or the summary included).
RunResult run_scene(const RunOptions& options);

}  // namespace pendular
