#include "progress.hpp"

#include <spdlog/spdlog.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "pendular/logging.hpp"

namespace pendular::app {
namespace {

double clamp01(double f) { return std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0; }

std::string percent(double f, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%5.*f %%", decimals, 100.0 * f);
  return buf;
}

}  // namespace

ProgressReporter::ProgressReporter(ProgressOptions options) : options_(options) {
  terminal_ = options_.terminal < 0 ? ::isatty(STDERR_FILENO) == 1 : options_.terminal > 0;
  // A log line on the terminal clears the bar first (the next update draws it again
  // below the line), so that lines and bar do not run into each other.
  if (terminal_) set_console_line_hook([this] { suspend(); });
}

ProgressReporter::~ProgressReporter() {
  if (terminal_) set_console_line_hook({});
  finish();
}

std::string ProgressReporter::format_duration(double s) {
  if (!(s >= 0.0) || !std::isfinite(s)) return "--";
  const long t = std::lround(s);
  char buf[32];
  if (t < 60)
    std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else if (t < 86400)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else
    std::snprintf(buf, sizeof buf, "%ldd%02ldh", t / 86400, (t % 86400) / 3600);
  return buf;
}

std::string ProgressReporter::render(const std::string& stage, double stage_fraction, double overall_fraction,
                                     double strain, double steps_per_s, double eta_s, int bar_width, bool eta_is_bound) {
  const double f = clamp01(overall_fraction);
  const int filled = static_cast<int>(std::floor(f * bar_width + 1e-9));
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(bar_width - filled), '-');
  char buf[256];
  const std::string eta_text = (eta_is_bound && eta_s >= 0 ? "<=" : "") + format_duration(eta_s);
  std::snprintf(buf, sizeof buf, "%s %3.0f%% | strain %6.2f %% | [%s] %s | stage ETA %s | %.3g steps/s", stage.c_str(),
                100.0 * clamp01(stage_fraction), std::isfinite(strain) ? 100.0 * strain : 0.0, bar.c_str(),
                percent(f, 1).c_str(), eta_text.c_str(), std::isfinite(steps_per_s) ? steps_per_s : 0.0);
  return buf;
}

double ProgressReporter::eta(double stage_fraction, Clock::time_point now) const {
  const double done = clamp01(stage_fraction) - start_fraction_;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (done <= 1e-6 || elapsed <= 0.0) return -1.0;
  return elapsed * (1.0 - clamp01(stage_fraction)) / done;
}

int ProgressReporter::columns() const {
  winsize w{};
  if (::ioctl(fileno(options_.stream), TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 0;  // unknown: no truncation
}

void ProgressReporter::draw(const std::string& text) {
  std::string line = text;
  // A line longer than the terminal wraps, and \r would then redraw only its tail.
  const int cols = columns();
  if (cols > 1 && line.size() >= static_cast<size_t>(cols)) line.resize(static_cast<size_t>(cols - 1));
  std::string out = "\r" + line;
  if (line.size() < last_width_) out.append(last_width_ - line.size(), ' ');  // erase a longer old line
  std::fputs(out.c_str(), options_.stream);
  std::fflush(options_.stream);
  last_width_ = line.size();
  drawn_ = true;
}

void ProgressReporter::update(const std::string& stage, double stage_fraction, double overall_fraction, double strain,
                              double steps_per_s) {
  ProgressInfo p;
  p.stage = stage;
  p.stage_fraction = stage_fraction;
  p.overall_fraction = overall_fraction;
  p.axial_strain = strain;
  p.steps_per_s = steps_per_s;
  update(p);
}

void ProgressReporter::update(const ProgressInfo& p) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const Clock::time_point now = Clock::now();
  if (!started_ || p.stage != eta_stage_) {
    started_ = true;
    eta_stage_ = p.stage;
    start_ = now;
    start_fraction_ = clamp01(p.stage_fraction);
  }
  if (p.stage_fraction_exact) {
    show(p.stage, p.stage_fraction, p.overall_fraction, p.axial_strain, p.steps_per_s, eta(p.stage_fraction, now), false);
  } else {
    // An estimated fraction gives no honest rate; the step budget bounds the time left.
    const double bound = p.stage_steps_left >= 0 && p.steps_per_s > 0 ? static_cast<double>(p.stage_steps_left) / p.steps_per_s : -1.0;
    show(p.stage, p.stage_fraction, p.overall_fraction, p.axial_strain, p.steps_per_s, bound, true);
  }
}

void ProgressReporter::show(const std::string& stage, double stage_fraction, double overall_fraction, double strain,
                            double steps_per_s, double eta_s, bool eta_is_bound) {
  const Clock::time_point now = Clock::now();
  const bool new_stage = stage != last_stage_;
  const double since = std::chrono::duration<double>(now - last_output_).count();
  const double interval = terminal_ ? options_.redraw_interval_s : options_.log_interval_s;
  if (terminal_) last_line_ = render(stage, stage_fraction, overall_fraction, strain, steps_per_s, eta_s, 24, eta_is_bound);
  if (!new_stage && last_output_ != Clock::time_point{} && since < interval) return;
  last_output_ = now;
  last_stage_ = stage;
  if (terminal_) {
    draw(last_line_);
  } else {
    spdlog::info("progress: {} {:.1f} % of the stage, {:.1f} % of the run, axial strain {:.3f} %, {:.3g} steps/s, stage ETA {}{}",
                 stage, 100.0 * clamp01(stage_fraction), 100.0 * clamp01(overall_fraction),
                 std::isfinite(strain) ? 100.0 * strain : 0.0, steps_per_s, eta_is_bound && eta_s >= 0 ? "<=" : "",
                 format_duration(eta_s));
  }
}

void ProgressReporter::suspend() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (!terminal_ || !drawn_) return;
  std::string out = "\r";
  out.append(last_width_, ' ');
  out += '\r';
  std::fputs(out.c_str(), options_.stream);
  std::fflush(options_.stream);
  drawn_ = false;
  last_width_ = 0;
  last_output_ = Clock::time_point{};  // redraw at the next update
}

void ProgressReporter::finish() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  // A bar cleared by a log line (the run's "run finished") stays cleared: drawn again
  // it would show a state older than the lines above it.
  if (!terminal_ || last_line_.empty() || !drawn_) {
    last_line_.clear();
    return;
  }
  std::fputs("\n", options_.stream);
  std::fflush(options_.stream);
  drawn_ = false;
  last_width_ = 0;
  last_line_.clear();
}

}  // namespace pendular::app
