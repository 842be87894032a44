#pragma once
// The study's tables (DESIGN.md, "Studies"): every case's metrics from its run
// directory (summary.json keys; timeseries columns at an axial strain, at the peak and
// over the critical window), their relative errors against the reference case, and
// DIR/study.csv, DIR/study.json and DIR/report.md. A metric that cannot be computed is
// an empty cell with the reason, never a made-up number.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "pendular/study_file.hpp"

namespace pendular {

// timeseries.csv of a run: columns by name without the unit ("q" for "q [Pa]").
struct Timeseries {
  std::vector<std::string> names;
  std::vector<std::string> stage;             // the stage column
  std::vector<std::vector<double>> columns;   // NaN for an empty cell
  const std::vector<double>* column(const std::string& name) const;
};
Timeseries read_timeseries(const std::string& path);

struct MetricValue {
  std::optional<double> value;
  std::string reason;  // why there is no value
};

// One metric of one finished run. The timeseries rows are those of the run's last
// stage (the shearing stage), in which `name@0.05` is interpolated linearly in the
// axial strain, `name@peak` is taken at the row of largest q, `name@critical` averaged
// from summary.json's critical_window.axial_strain_from on.
MetricValue case_metric(const StudyMetric& m, const nlohmann::json& summary, const Timeseries& ts);

// What the study runner knows of each case beyond its directory (Study::cases order):
// a reason for a failed case ("" when it did not fail in this invocation), and notes
// (one scene with another case) for study.csv's `notes` and report.md.
struct CaseOutcome {
  std::string failure;  // non-empty: failed, with this reason
  std::vector<std::string> notes;
};

// "cases A and B are one scene (identical <how>): material.friction = 0.3 against 0.5
// changes nothing in it".
std::string same_scene_sentence(const Study& study, size_t first, size_t second, const std::string& how);

// The distinct warnings of a run's log (log.txt, or the study's logs/<case>.txt): the
// text after "[warning] ", in order of first appearance.
std::vector<std::string> log_warnings(const std::string& log_path);

// Writes study.csv, study.json and report.md into out_dir. Returns the number of cases
// done (summary.json present). Beside the metrics, each case's `notes`: its full name
// where shortened, the runner's notes, another case whose timeseries.csv is byte for
// byte its own (an axis that changed nothing), and its log's warnings that name a
// varied path (a value the scene overrode); report.md lists every case's warnings.
int collate_study(const Study& study, const std::string& out_dir, const std::vector<CaseOutcome>& outcomes);

}  // namespace pendular
