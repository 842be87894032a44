#pragma once
// Progress of `pendular run`: on a terminal, one status line redrawn in place (\r) at
// most 10 times a second:
//   triaxial-compression  62% | strain 12.34 % | [#########-------]  58.1 % | stage ETA 1h02m | 3.41e+05 steps/s
// (stage and its own % done, axial strain, a bar and % done of the whole run, the time
// left in the current stage, steps per second). Stages differ in cost by orders of
// magnitude (a paper run spends ~10 % of its time preparing and ~90 % shearing), so
// the ETA is the current stage's, from its own progress. A stage whose progress is an
// estimate (a servo stage: the distance to its target, shown as the largest value
// reached, so it never goes back) has its ETA from its step budget instead, marked as
// an upper bound: "stage ETA <=12m05s". Otherwise (a log file, a pipe, a batch job) a plain spdlog::info
// line at most every 10 seconds, and at each change of stage.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

#include "pendular/runner.hpp"

namespace pendular::app {

struct ProgressOptions {
  int terminal = -1;               // -1: isatty(stderr); 0: plain log lines; 1: the redrawn bar
  double redraw_interval_s = 0.1;  // the bar
  double log_interval_s = 10.0;    // plain lines
  std::FILE* stream = stderr;      // where the bar is drawn
};

class ProgressReporter {
 public:
  explicit ProgressReporter(ProgressOptions options = {});
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // stage_fraction, overall_fraction in [0, 1]; strain: axial strain as a fraction
  // (shown in %); steps_per_s: the current rate. Cheap when nothing is due: call it
  // every few hundred steps. The ETA comes from the progress of stage_fraction since
  // the stage began (or, for a resumed run, since the first call) and the wall time since.
  void update(const std::string& stage, double stage_fraction, double overall_fraction, double strain,
              double steps_per_s);
  // The runner's report: for an estimated stage fraction (p.stage_fraction_exact
  // false), the ETA is p.stage_steps_left / p.steps_per_s, an upper bound ("--" without
  // a budget).
  void update(const ProgressInfo& p);
  // Clears the bar so that a log line can be written; the next update redraws it.
  void suspend();
  // Ends the bar's line where the bar is on screen (terminal); one cleared by a log
  // line stays cleared; idempotent.
  void finish();

  bool terminal() const { return terminal_; }
  // The status line for these values (no \r, no padding); `eta_s` < 0: unknown;
  // `eta_is_bound`: shown as "<=" the value.
  static std::string render(const std::string& stage, double stage_fraction, double overall_fraction, double strain,
                            double steps_per_s, double eta_s, int bar_width = 24, bool eta_is_bound = false);
  static std::string format_duration(double seconds);  // 45s, 12m05s, 3h07m, 2d04h; "--" if < 0

 private:
  using Clock = std::chrono::steady_clock;
  double eta(double stage_fraction, Clock::time_point now) const;
  void show(const std::string& stage, double stage_fraction, double overall_fraction, double strain, double steps_per_s,
            double eta_s, bool eta_is_bound);
  void draw(const std::string& line);
  int columns() const;

  ProgressOptions options_;
  bool terminal_ = false;
  bool started_ = false;
  bool drawn_ = false;  // a bar line is on screen and not ended
  Clock::time_point start_, last_output_;
  double start_fraction_ = 0.0;       // of the stage, when its timing began
  std::string eta_stage_;
  std::string last_stage_;
  std::string last_line_;
  size_t last_width_ = 0;
  // update() runs on the runner's thread, suspend() from the log sink on any thread's line.
  std::recursive_mutex mutex_;
};

}  // namespace pendular::app
