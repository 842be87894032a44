#include "pendular/run_summary.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace pendular {

nlohmann::json stage_end_record(const std::string& stage, const Simulation& sim, const StateMeasures& m,
                                double axial_strain) {
  return {{"stage", stage},
          {"end_step", sim.step_count()},
          {"end_time", sim.time()},
          {"void_ratio", m.void_ratio},
          {"p", m.p},
          {"q", m.q},
          {"sigma", {m.sigma[0], m.sigma[1], m.sigma[2]}},
          {"omega_s", m.omega_s},
          {"omega_w", m.omega_w},
          {"unbalanced_force_ratio", m.unbalanced_force_ratio},
          {"friction", sim.material().friction},
          {"axial_strain", axial_strain}};
}

nlohmann::json run_summary(const Simulation& sim, const RunSummaryInputs& in) {
  nlohmann::json summary;
  summary["config"] = in.config;
  summary["particles"] = sim.particles().size();
  summary["steps"] = sim.step_count();
  summary["time_s"] = sim.time();
  summary["stages"] = in.stage_ends;
  summary["wall_time_s"] = in.wall_time_s;
  summary["cpu_time_s"] = in.cpu_time_s;
  if (!in.times_cover_whole_run) summary["times_cover"] = "the last invocation only";
  const auto& curve = in.curve;
  // Which stage the peak and the critical state are of (null: none sheared).
  summary["shearing_stage"] = in.shearing_stage >= 0 ? nlohmann::json(in.shearing_stage) : nlohmann::json(nullptr);
  if (curve.empty()) {
    // No shearing stage: the contract's keys stay, with nothing computed in them (a
    // tool reads null, not a missing key or a 0).
    for (const char* k : {"peak_q", "axial_strain_at_peak", "peak_window", "critical_q", "critical_e", "critical_window"})
      summary[k] = nullptr;
    summary["critical_state_reached"] = false;
    return summary;
  }
  size_t ip = 0;
  for (size_t k = 0; k < curve.size(); ++k)
    if (curve[k].q > curve[ip].q) ip = k;
  const double max_strain = curve.back().axial_strain;
  // The last critical_window of axial strain, from the shearing's start at most (a test
  // shorter than the window averages all of it, and says where it starts).
  const double critical_from = std::max(curve.front().axial_strain, max_strain - in.critical_window);
  double qs = 0, es = 0;
  int n = 0;
  for (const auto& r : curve)
    if (r.axial_strain >= critical_from) {
      qs += r.q;
      es += r.void_ratio;
      ++n;
    }
  summary["peak_q"] = curve[ip].q;
  summary["axial_strain_at_peak"] = curve[ip].axial_strain;
  summary["peak_window"] = {{"axial_strain_from", curve.front().axial_strain}, {"axial_strain_to", max_strain}};
  // A peak in the first 0.1 % of axial strain after a sudden start (the axial walls at
  // the full rate from the first step) may be the stress wave of that start rather than
  // the sample's strength (a dry paper-scale sample at 150 /s: 18.7 kPa in the first 1e-5
  // against a peak of ~14): said loudly, and in the summary. After a ramped start it is
  // the sample's own: a dense 700 kPa paper run peaked at 34.7 kPa at 0.05-0.07 % with
  // and without a 0.5 % ramp (docs/runs/paper-dense-700kPa-session25/), so it is only
  // logged.
  constexpr double kStartTransientStrain = 1e-3;
  if (curve[ip].axial_strain < curve.front().axial_strain + kStartTransientStrain && max_strain > 0.01) {
    const std::string where = "peak_q = " + std::to_string(curve[ip].q) + " Pa lies at axial strain " +
                              std::to_string(curve[ip].axial_strain) + ", within the first 0.1 % of shearing";
    if (in.shear_ramp_strain > 0.0) {
      spdlog::info("{}, with the rate ramped in over ramp_strain = {}: an early peak of the sample's own, not the "
                   "stress wave of a sudden start",
                   where, in.shear_ramp_strain);
    } else {
      const std::string why = where +
                              ", after a start at the full rate: it may be that start's stress wave, not the "
                              "sample's peak; a run with the rate ramped in (triaxial-compression's ramp_strain) "
                              "tells the two apart";
      summary["peak_warning"] = why;
      spdlog::warn("{}", why);
    }
  }
  summary["critical_q"] = n ? qs / n : 0.0;
  summary["critical_e"] = n ? es / n : 0.0;
  summary["critical_window"] = {{"axial_strain_from", critical_from},
                                {"axial_strain_to", max_strain},
                                {"samples", n}};
  constexpr double kCriticalStateStrain = 0.3;  // DESIGN.md: a test that reaches 30 %
  summary["critical_state_reached"] = max_strain >= kCriticalStateStrain;
  if (!(max_strain >= kCriticalStateStrain)) {
    // The means are kept (a tool may want the end of a short test), but said not to be
    // a critical state, in the summary and the log, as the study tables say it (session
    // 29's audit: the log said nothing).
    const std::string note = "the test ended at axial strain " + std::to_string(max_strain) +
                             ", below the 0.30 a critical state needs: critical_q and critical_e are the means over "
                             "its last " + std::to_string(max_strain - critical_from) +
                             " of axial strain, not a critical state";
    summary["critical_state_note"] = note;
    spdlog::info("{}", note);  // (not a warning: a short test is often meant, and its study row says it too)
  }
  return summary;
}

namespace {

// The keys above that hold numbers (kept beside the code that writes them).
const std::vector<std::string> kTopNumbers = {"particles",  "steps",      "time_s", "wall_time_s", "cpu_time_s",
                                              "peak_q",     "axial_strain_at_peak", "critical_q",  "critical_e",
                                              "shearing_stage"};
const std::vector<std::string> kWindowNumbers = {"axial_strain_from", "axial_strain_to", "samples"};
const std::vector<std::string> kStageNumbers = {"end_step", "end_time", "void_ratio", "p", "q", "omega_s", "omega_w",
                                                "unbalanced_force_ratio", "friction", "axial_strain", "steps",
                                                "elapsed_wall_s", "elapsed_cpu_s",
                                                // triaxial-compression's StageOutcome figures
                                                "lateral_stress_error_mean", "lateral_stress_error_max"};

bool one_of(const std::string& s, const std::vector<std::string>& list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

bool is_index(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

std::string joined(const std::vector<std::string>& list) {
  std::string s;
  for (const auto& k : list) s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace

bool summary_may_hold_number(const std::string& path) {
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (parts.size() == 1) return one_of(parts[0], kTopNumbers);
  if (parts.size() == 2 && (parts[0] == "critical_window" || parts[0] == "peak_window"))
    return one_of(parts[1], kWindowNumbers) && (parts[0] == "critical_window" || parts[1] != "samples");
  if (parts[0] != "stages" || !is_index(parts[1])) return false;
  if (parts.size() == 3) return one_of(parts[2], kStageNumbers);
  return parts.size() == 4 && parts[2] == "sigma" && (parts[3] == "0" || parts[3] == "1" || parts[3] == "2");
}

std::string summary_numbers_described() {
  return joined(kTopNumbers) + ", critical_window." + joined(kWindowNumbers) + " (peak_window the same but samples), " +
         "stages.N.(" + joined(kStageNumbers) + "), stages.N.sigma.0-2";
}

}  // namespace pendular
