#include "pendular/study_collation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "pendular/atomic_file.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/error.hpp"

namespace fs = std::filesystem;

namespace pendular {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.8g", v);
  return buf;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) r += c == '"' ? std::string("\"\"") : std::string(1, c);
  return r + "\"";
}

std::string fixed(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// "material.friction = 0.3 against 0.5, seed 1 against 2": what cases i and j differ in.
std::string differences(const Study& st, size_t i, size_t j) {
  std::string d;
  for (size_t a = 0; a < st.axes.size(); ++a) {
    const std::string x = value_text(st.cases[i].values[a]), y = value_text(st.cases[j].values[a]);
    if (x != y)
      d += (d.empty() ? "" : ", ") + st.axes[a] + " = " + (x.empty() ? "(the base's)" : x) + " against " +
           (y.empty() ? "(the base's)" : y);
  }
  if (st.cases[i].seed != st.cases[j].seed)
    d += (d.empty() ? "" : ", ") + std::string("seed ") +
         (st.cases[i].seed ? std::to_string(*st.cases[i].seed) : "(the base's)") + " against " +
         (st.cases[j].seed ? std::to_string(*st.cases[j].seed) : "(the base's)");
  return d;
}

// A varied path as the scene's own messages spell it too: "stages[2].strain_rate".
std::string bracketed(const std::string& path) {
  std::string r;
  size_t start = 0;
  for (;;) {
    const size_t dot = path.find('.', start);
    const std::string word = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const bool index = !word.empty() && word.find_first_not_of("0123456789") == std::string::npos;
    r += index ? "[" + word + "]" : (r.empty() ? "" : ".") + word;
    if (dot == std::string::npos) return r;
    start = dot + 1;
  }
}

}  // namespace

std::string same_scene_sentence(const Study& st, size_t first, size_t second, const std::string& how) {
  const std::string d = differences(st, first, second);
  return "cases " + st.cases[first].name + " and " + st.cases[second].name + " are one scene (identical " + how + ")" +
         (d.empty() ? std::string() : ": " + d + (d.find(", ") == std::string::npos ? " changes" : " change") + " nothing in it");
}

std::vector<std::string> log_warnings(const std::string& log_path) {
  std::vector<std::string> out;
  std::ifstream in(log_path);
  std::string line;
  const std::string marker = "[warning] ";
  while (std::getline(in, line)) {
    const size_t at = line.find(marker);
    if (at == std::string::npos) continue;
    const std::string text = line.substr(at + marker.size());
    if (std::find(out.begin(), out.end(), text) == out.end()) out.push_back(text);
  }
  return out;
}

const std::vector<double>* Timeseries::column(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &columns[i];
  return nullptr;
}

Timeseries read_timeseries(const std::string& path) {
  Timeseries ts;
  std::ifstream in(path);
  if (!in) throw RunError(path + " cannot be read");
  std::string line;
  if (!std::getline(in, line)) return ts;
  size_t stage_col = std::string::npos;
  for (auto& h : split(line)) {
    const auto sp = h.find(" [");
    ts.names.push_back(sp == std::string::npos ? h : h.substr(0, sp));
    if (ts.names.back() == "stage") stage_col = ts.names.size() - 1;
  }
  ts.columns.assign(ts.names.size(), {});
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    for (size_t c = 0; c < ts.names.size(); ++c) {
      double v = kNaN;
      if (c < cells.size() && !cells[c].empty() && c != stage_col) {
        char* end = nullptr;
        v = std::strtod(cells[c].c_str(), &end);
        if (end == cells[c].c_str()) v = kNaN;
      }
      ts.columns[c].push_back(v);
    }
    ts.stage.push_back(stage_col < cells.size() ? cells[stage_col] : "");
  }
  return ts;
}

namespace {

// DESIGN.md: the critical state is the mean over the last window of a test that reaches
// 30 % of axial strain. summary.json keeps its means of a shorter test beside
// critical_state_reached: false; a study's table, which has no such column, leaves them
// out with the reason (a number there read as the critical state).
std::optional<std::string> critical_state_missing(const StudyMetric& m, const nlohmann::json& summary) {
  const bool critical = m.at == StudyMetric::At::Critical ||
                        (m.at == StudyMetric::At::Summary && (m.column == "critical_q" || m.column == "critical_e"));
  if (!critical || !summary.contains("critical_state_reached") || !summary["critical_state_reached"].is_boolean() ||
      summary["critical_state_reached"].get<bool>())
    return std::nullopt;
  std::string to = "?";
  if (summary.contains("critical_window") && summary["critical_window"].is_object() &&
      summary["critical_window"].contains("axial_strain_to") && summary["critical_window"]["axial_strain_to"].is_number())
    to = fixed(summary["critical_window"]["axial_strain_to"].get<double>(), 4);
  return m.text + ": no critical state (the test ended at axial strain " + to +
         ", below the 0.30 a critical state needs; summary.json's critical_state_reached is false)";
}

}  // namespace

MetricValue case_metric(const StudyMetric& m, const nlohmann::json& summary, const Timeseries& ts) {
  MetricValue r;
  if (auto missing = critical_state_missing(m, summary)) return {std::nullopt, *missing};
  if (m.at == StudyMetric::At::Summary) {
    // A key, or a dotted path into summary.json (stages.1.void_ratio: e after consolidation).
    const nlohmann::json* node = &summary;
    size_t start = 0;
    for (;;) {
      const size_t dot = m.column.find('.', start);
      const std::string key = m.column.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      const bool index = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
      if (node->is_object() && node->contains(key)) {
        node = &(*node)[key];
      } else if (index && node->is_array() && std::stoul(key) < node->size()) {
        node = &(*node)[std::stoul(key)];
      } else {
        node = nullptr;
        break;
      }
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    if (!node || !node->is_number()) {
      r.reason = m.text + ": summary.json has no number " + m.column;
    } else {
      r.value = node->get<double>();
    }
    return r;
  }
  const std::vector<double>* col = ts.column(m.column);
  const std::vector<double>* strain = ts.column("axial_strain");
  const std::vector<double>* q = ts.column("q");
  if (!col) return {std::nullopt, m.text + ": timeseries.csv has no column " + m.column};
  if (!strain || !q) return {std::nullopt, m.text + ": timeseries.csv has no axial_strain or q column"};
  if (!summary.contains("stages") || !summary["stages"].is_array() || summary["stages"].empty())
    return {std::nullopt, m.text + ": summary.json names no stages"};
  const std::string shearing = summary["stages"].back().value("stage", "");
  // The last stage's rows: the trailing rows of its name from its start row on (the
  // first row at the step where the stage before it ended). A stage's name is its type,
  // so an earlier stage of the same type (a second test) is not among them.
  const auto& stage_list = summary["stages"];
  const nlohmann::json* before = stage_list.size() >= 2 ? &stage_list[stage_list.size() - 2] : nullptr;
  const double start_step = before && before->contains("end_step") && (*before)["end_step"].is_number()
                                ? (*before)["end_step"].get<double>()
                                : -1.0;
  const std::vector<double>* step = ts.column("step");
  std::vector<size_t> rows;
  for (size_t k = ts.stage.size(); k-- > 0;) {
    if (ts.stage[k] != shearing) break;
    if (step && start_step >= 0.0 && !((*step)[k] >= start_step)) break;
    rows.push_back(k);
    if (step && (*step)[k] == start_step) break;  // the stage's start row
  }
  std::reverse(rows.begin(), rows.end());
  if (rows.empty()) return {std::nullopt, m.text + ": timeseries.csv has no rows of the last stage " + shearing};
  switch (m.at) {
    case StudyMetric::At::Strain: {
      // Linear interpolation between the rows (with a value) that bracket the strain.
      long below = -1, above = -1;
      for (size_t k : rows) {
        if (std::isnan((*col)[k]) || std::isnan((*strain)[k])) continue;
        if ((*strain)[k] <= m.strain) below = static_cast<long>(k);
        if ((*strain)[k] >= m.strain && above < 0) above = static_cast<long>(k);
      }
      if (below < 0 || above < 0) {
        double lo = kNaN, hi = kNaN;
        for (size_t k : rows)
          if (!std::isnan((*col)[k])) {
            if (std::isnan(lo)) lo = (*strain)[k];
            hi = (*strain)[k];
          }
        return {std::nullopt, m.text + ": " + shearing + " has " + m.column + " from axial strain " + fixed(lo, 4) + " to " +
                                  fixed(hi, 4) + " only"};
      }
      const double s0 = (*strain)[below], s1 = (*strain)[above], v0 = (*col)[below], v1 = (*col)[above];
      r.value = s1 > s0 ? v0 + (v1 - v0) * (m.strain - s0) / (s1 - s0) : v0;
      return r;
    }
    case StudyMetric::At::Peak: {
      size_t ip = rows.front();
      for (size_t k : rows)
        if ((*q)[k] > (*q)[ip]) ip = k;
      if (std::isnan((*col)[ip])) return {std::nullopt, m.text + ": " + m.column + " is empty at the peak row"};
      r.value = (*col)[ip];
      return r;
    }
    case StudyMetric::At::Critical: {
      if (!summary.contains("critical_window") || !summary["critical_window"].contains("axial_strain_from"))
        return {std::nullopt, m.text + ": summary.json has no critical_window"};
      const double from = summary["critical_window"]["axial_strain_from"].get<double>();
      double sum = 0;
      int n = 0;
      for (size_t k : rows)
        if ((*strain)[k] >= from && !std::isnan((*col)[k])) {
          sum += (*col)[k];
          ++n;
        }
      if (n == 0) return {std::nullopt, m.text + ": no row of " + m.column + " in the critical window"};
      r.value = sum / n;
      return r;
    }
    case StudyMetric::At::Summary:
      break;
  }
  return r;
}

int collate_study(const Study& st, const std::string& out_dir, const std::vector<CaseOutcome>& outcomes) {
  struct Row {
    std::string status, reason;
    std::vector<MetricValue> metrics;
    std::optional<double> wall, cpu, rate;
    std::optional<long long> seed;  // the case's seed: the study's, or its scene's own
    std::vector<std::string> notes, warnings;
    // timeseries.csv's size and hash (done cases), to find identical runs without
    // holding every file (a paper-scale run's is tens of MB).
    std::optional<std::pair<size_t, size_t>> timeseries;
  };
  std::vector<Row> rows(st.cases.size());
  int done = 0;
  for (size_t i = 0; i < st.cases.size(); ++i) {
    Row& row = rows[i];
    const fs::path dir = fs::path(out_dir) / "cases" / st.cases[i].name;
    const fs::path summary_path = dir / "summary.json";
    row.metrics.assign(st.metrics.size(), {});
    if (st.cases[i].full_name != st.cases[i].name)
      row.notes.push_back("its name is shortened to fit a file name; in full: " + st.cases[i].full_name);
    if (i < outcomes.size()) row.notes.insert(row.notes.end(), outcomes[i].notes.begin(), outcomes[i].notes.end());
    // A study without seeds: the seed its base scene gave the case (a generated
    // packing's), from the case's resolved config, so that the column says it.
    if (st.cases[i].seed) {
      row.seed = *st.cases[i].seed;
    } else if (fs::exists(dir / "config.resolved.yaml")) {
      try {
        const YAML::Node seed = YAML::LoadFile((dir / "config.resolved.yaml").string())["particles"]["generate"]["seed"];
        if (seed && seed.IsScalar()) row.seed = seed.as<long long>();
      } catch (const YAML::Exception&) {
      }
    }
    if (i < outcomes.size() && !outcomes[i].failure.empty()) {
      row.status = "failed";
      row.reason = outcomes[i].failure;
    } else if (!fs::exists(summary_path)) {
      row.status = "pending";
    } else {
      row.status = "done";
      ++done;
      // Its warnings; those naming a varied path say the axis value did not act as
      // given (a later stage's friction_after over material.friction), which a user
      // reading a 0 % error must see beside the numbers.
      row.warnings = log_warnings((dir / "log.txt").string());
      for (const auto& w : row.warnings)
        for (const auto& a : st.axes)
          if (w.find(a) != std::string::npos || w.find(bracketed(a)) != std::string::npos) {
            row.notes.push_back("its log warns: " + w);
            break;
          }
      {
        std::ifstream ts_in(dir / "timeseries.csv", std::ios::binary);
        std::stringstream bytes;
        bytes << ts_in.rdbuf();
        const std::string b = bytes.str();
        if (!b.empty()) row.timeseries = std::pair{b.size(), std::hash<std::string>{}(b)};
      }
      std::vector<std::string> reasons;
      try {
        const nlohmann::json summary = nlohmann::json::parse(std::ifstream(summary_path));
        const Timeseries ts = read_timeseries((dir / "timeseries.csv").string());
        // A stage that stopped short of its target (a consolidation without equilibrium):
        // the metrics are of that state, and the reason says so.
        if (summary.contains("stages") && summary["stages"].is_array())
          for (size_t k = 0; k < summary["stages"].size(); ++k) {
            const auto& stage = summary["stages"][k];
            if (stage.value("target_reached", true)) continue;
            reasons.push_back("stages." + std::to_string(k) + " (" + stage.value("stage", std::string("?")) +
                              ") did not reach its target: " + stage.value("why_not", std::string("?")));
          }
        for (size_t k = 0; k < st.metrics.size(); ++k) {
          row.metrics[k] = case_metric(st.metrics[k], summary, ts);
          if (!row.metrics[k].value) reasons.push_back(row.metrics[k].reason);
        }
        if (summary.contains("wall_time_s") && summary["wall_time_s"].is_number()) {
          row.wall = summary["wall_time_s"].get<double>();
          if (summary.contains("cpu_time_s") && summary["cpu_time_s"].is_number())
            row.cpu = summary["cpu_time_s"].get<double>();
          if (summary.contains("particles") && summary.contains("steps") && *row.wall > 0)
            row.rate = summary["particles"].get<double>() * summary["steps"].get<double>() / *row.wall;
        }
      } catch (const std::exception& e) {
        reasons.push_back(std::string("the run's outputs cannot be read: ") + e.what());
      }
      for (const auto& r : reasons) row.reason += (row.reason.empty() ? "" : "; ") + r;
    }
  }
  // Runs whose timeseries.csv are byte for byte one (the same size and 64-bit hash):
  // whatever their axes moved changed nothing (an axis value the scene overrides, a knob the run never reads).
  std::vector<int> identical_to(st.cases.size(), -1);
  for (size_t i = 0; i < st.cases.size(); ++i) {
    if (!rows[i].timeseries) continue;
    for (size_t j = 0; j < i && identical_to[i] < 0; ++j)
      if (rows[j].timeseries && *rows[j].timeseries == *rows[i].timeseries) identical_to[i] = static_cast<int>(j);
    if (identical_to[i] < 0) continue;
    const size_t j = static_cast<size_t>(identical_to[i]);
    const std::string d = differences(st, j, i);
    const std::string note = "its timeseries.csv is byte for byte case " + st.cases[j].name + "'s" +
                             (d.empty() ? std::string() : ": " + d + " changed nothing in this run");
    rows[i].notes.push_back(note);
    rows[j].notes.push_back("its timeseries.csv is byte for byte case " + st.cases[i].name + "'s");
  }

  // Relative errors against the reference.
  auto error_of = [&](size_t i, size_t k) -> MetricValue {
    if (st.reference < 0) return {std::nullopt, "no reference"};
    const MetricValue& ref = rows[st.reference].metrics[k];
    const MetricValue& v = rows[i].metrics[k];
    if (!v.value) return {std::nullopt, ""};
    if (!ref.value) return {std::nullopt, st.metrics[k].text + "_error: the reference has no value"};
    if (*ref.value == 0) return {std::nullopt, st.metrics[k].text + "_error: the reference value is 0"};
    return {(*v.value - *ref.value) / std::fabs(*ref.value), ""};
  };

  nlohmann::json cases = nlohmann::json::array();
  std::string csv = "case";
  for (const auto& a : st.axes) csv += "," + csv_cell(a);
  // DESIGN.md's columns in its order, then this project's two more (cpu_time_s, notes),
  // so that a reader that takes the contract's columns by position finds them there.
  csv += ",seed,status,reason";
  for (const auto& m : st.metrics) csv += "," + csv_cell(m.text);
  for (const auto& m : st.metrics) csv += "," + csv_cell(m.text + "_error");
  csv += ",wall_time_s,particle_steps_per_s,cpu_time_s,notes\n";
  for (size_t i = 0; i < st.cases.size(); ++i) {
    const StudyCase& c = st.cases[i];
    Row& row = rows[i];
    std::vector<MetricValue> errors;
    for (size_t k = 0; k < st.metrics.size(); ++k) {
      errors.push_back(error_of(i, k));
      if (!errors.back().value && !errors.back().reason.empty() && errors.back().reason != "no reference" &&
          row.status == "done")
        row.reason += (row.reason.empty() ? "" : "; ") + errors.back().reason;
    }
    std::string line = csv_cell(c.name);
    nlohmann::json values = nlohmann::json::object();
    for (size_t a = 0; a < st.axes.size(); ++a) {
      line += ',';
      line += csv_cell(value_text(c.values[a]));
      values[st.axes[a]] = value_text(c.values[a]);
    }
    std::string notes;
    for (const auto& n : row.notes) notes += (notes.empty() ? "" : "; ") + n;
    line += "," + (row.seed ? std::to_string(*row.seed) : std::string()) + "," + row.status + "," + csv_cell(row.reason);
    nlohmann::json metrics = nlohmann::json::object(), errs = nlohmann::json::object();
    for (size_t k = 0; k < st.metrics.size(); ++k) {
      line += ',';
      if (row.metrics[k].value) line += num(*row.metrics[k].value);
      metrics[st.metrics[k].text] = row.metrics[k].value ? nlohmann::json(*row.metrics[k].value) : nlohmann::json();
    }
    for (size_t k = 0; k < st.metrics.size(); ++k) {
      line += ',';
      if (errors[k].value) line += num(*errors[k].value);
      errs[st.metrics[k].text] = errors[k].value ? nlohmann::json(*errors[k].value) : nlohmann::json();
    }
    line += "," + (row.wall ? num(*row.wall) : std::string()) + "," + (row.rate ? num(*row.rate) : std::string()) + "," +
            (row.cpu ? num(*row.cpu) : std::string()) + "," + csv_cell(notes);
    csv += line + "\n";
    cases.push_back({{"case", c.name},
                     {"full_name", c.full_name},
                     {"notes", row.notes},
                     {"warnings", row.warnings},
                     {"values", values},
                     {"seed", row.seed ? nlohmann::json(*row.seed) : nlohmann::json()},
                     {"status", row.status},
                     {"reason", row.reason},
                     {"reference", static_cast<int>(i) == st.reference},
                     {"metrics", metrics},
                     {"errors", errs},
                     {"wall_time_s", row.wall ? nlohmann::json(*row.wall) : nlohmann::json()},
                     {"cpu_time_s", row.cpu ? nlohmann::json(*row.cpu) : nlohmann::json()},
                     {"particle_steps_per_s", row.rate ? nlohmann::json(*row.rate) : nlohmann::json()}});
  }

  // Seed scatter: the cases with the same axis values and different seeds.
  std::map<std::string, std::vector<size_t>> groups;
  std::vector<std::string> group_order;
  for (size_t i = 0; i < st.cases.size(); ++i) {
    if (!st.cases[i].seed) continue;
    std::string key;
    for (const auto& v : st.cases[i].values) key += value_text(v) + "\x1f";
    if (!groups.count(key)) group_order.push_back(key);
    groups[key].push_back(i);
  }
  nlohmann::json scatter = nlohmann::json::array();
  std::string scatter_md;
  for (const auto& key : group_order) {
    const auto& members = groups[key];
    if (members.size() < 2) continue;
    nlohmann::json g;
    nlohmann::json names = nlohmann::json::array();
    for (size_t i : members) names.push_back(st.cases[i].name);
    g["cases"] = names;
    g["values"] = cases[members.front()]["values"];
    nlohmann::json per = nlohmann::json::object();
    std::string md_line = "| " + st.cases[members.front()].name + " (" + std::to_string(members.size()) + " seeds) |";
    for (size_t k = 0; k < st.metrics.size(); ++k) {
      std::vector<double> v;
      for (size_t i : members)
        if (rows[i].metrics[k].value) v.push_back(*rows[i].metrics[k].value);
      if (v.size() < 2) {
        per[st.metrics[k].text] = {{"n", v.size()}, {"mean", nullptr}, {"std", nullptr}, {"relative_std", nullptr}};
        md_line += " |";
        continue;
      }
      double mean = 0, var = 0;
      for (double x : v) mean += x;
      mean /= static_cast<double>(v.size());
      for (double x : v) var += (x - mean) * (x - mean);
      const double sd = std::sqrt(var / static_cast<double>(v.size() - 1));  // sample standard deviation
      per[st.metrics[k].text] = {{"n", v.size()},
                                 {"mean", mean},
                                 {"std", sd},
                                 {"relative_std", mean != 0 ? nlohmann::json(sd / std::fabs(mean)) : nlohmann::json()}};
      md_line += " " + fixed(mean, 4) + " +- " + fixed(sd, 2) + (mean != 0 ? " (" + fixed(100 * sd / std::fabs(mean), 2) + " %)" : "") + " |";
    }
    g["metrics"] = per;
    scatter.push_back(g);
    scatter_md += md_line + "\n";
  }

  nlohmann::json doc;
  doc["study"] = st.path;
  doc["base"] = st.base_path;
  doc["axes"] = st.axes;
  nlohmann::json mnames = nlohmann::json::array();
  for (const auto& m : st.metrics) mnames.push_back(m.text);
  doc["metrics"] = mnames;
  doc["reference"] = st.reference >= 0 ? nlohmann::json(st.cases[st.reference].name) : nlohmann::json();
  doc["cases"] = cases;
  doc["seed_scatter"] = scatter;
  doc["done"] = done;

  // report.md: all cases, then per axis the cases that move only that knob, then the scatter.
  std::string md = "# Study " + st.path + "\n\nBase: `" + st.base_path + "`; " + std::to_string(done) + " of " +
                   std::to_string(st.cases.size()) + " cases done" +
                   (st.reference >= 0 ? "; reference: `" + st.cases[st.reference].name + "`" : std::string()) +
                   ". Errors are relative to the reference.\n\n## All cases\n\n| case | status |";
  for (const auto& m : st.metrics) md += " " + m.text + " |";
  md += " wall time [s] | CPU time [s] | particle-steps/s | reason |\n|---|---|";
  for (size_t k = 0; k < st.metrics.size() + 4; ++k) md += "---|";
  md += "\n";
  for (size_t i = 0; i < st.cases.size(); ++i) {
    md += "| " + st.cases[i].name + " | " + rows[i].status + " |";
    for (const auto& v : rows[i].metrics) {
      md += ' ';
      if (v.value) md += fixed(*v.value, 5);
      md += " |";
    }
    md += " " + (rows[i].wall ? fixed(*rows[i].wall, 4) : std::string()) + " | " +
          (rows[i].cpu ? fixed(*rows[i].cpu, 4) : std::string()) + " | " + (rows[i].rate ? fixed(*rows[i].rate, 3) : std::string()) + " | " + rows[i].reason + " |\n";
  }
  std::string notes_md, warnings_md;
  for (size_t i = 0; i < st.cases.size(); ++i) {
    for (const auto& n : rows[i].notes) notes_md += "- `" + st.cases[i].name + "`: " + n + "\n";
    if (rows[i].warnings.empty()) continue;
    constexpr size_t kShown = 8;
    warnings_md += "- `" + st.cases[i].name + "`:\n";
    for (size_t k = 0; k < rows[i].warnings.size() && k < kShown; ++k) warnings_md += "  - " + rows[i].warnings[k] + "\n";
    if (rows[i].warnings.size() > kShown)
      warnings_md += "  - (" + std::to_string(rows[i].warnings.size() - kShown) + " more in cases/" + st.cases[i].name +
                     "/log.txt)\n";
  }
  if (!notes_md.empty()) md += "\n## Notes\n\n" + notes_md;
  if (!warnings_md.empty()) md += "\n## Warnings in the cases' logs\n\n" + warnings_md;
  for (size_t a = 0; a < st.axes.size(); ++a) {
    std::vector<size_t> members;
    for (size_t i = 0; i < st.cases.size(); ++i) {
      bool only_this = true;
      for (size_t b = 0; b < st.axes.size(); ++b)
        if (b != a && st.reference >= 0 && value_text(st.cases[i].values[b]) != value_text(st.cases[st.reference].values[b]))
          only_this = false;
      if (st.reference >= 0 && st.cases[i].seed != st.cases[st.reference].seed) only_this = false;
      if (only_this) members.push_back(i);
    }
    md += "\n## " + st.axes[a] + "\n\n| value | wall-time factor | CPU-time factor |";
    for (const auto& m : st.metrics) md += " " + m.text + " (error) |";
    md += "\n|---|---|---|";
    for (size_t k = 0; k < st.metrics.size(); ++k) md += "---|";
    md += "\n";
    const double ref_wall = st.reference >= 0 && rows[st.reference].wall ? *rows[st.reference].wall : 0.0;
    const double ref_cpu = st.reference >= 0 && rows[st.reference].cpu ? *rows[st.reference].cpu : 0.0;
    for (size_t i : members) {
      // (A study without a reference has none to compare with: st.reference is -1.)
      const bool same_as_reference = st.reference >= 0 && static_cast<int>(i) != st.reference && rows[i].timeseries &&
                                     rows[st.reference].timeseries && *rows[i].timeseries == *rows[st.reference].timeseries;
      md += "| " + value_text(st.cases[i].values[a]) + (static_cast<int>(i) == st.reference ? " (reference)" : "") +
            (same_as_reference ? " (the reference's run byte for byte: see Notes)" : "") + " | " +
            (rows[i].wall && ref_wall > 0 ? fixed(*rows[i].wall / ref_wall, 3) : std::string()) + " | " +
            (rows[i].cpu && ref_cpu > 0 ? fixed(*rows[i].cpu / ref_cpu, 3) : std::string()) + " |";
      for (size_t k = 0; k < st.metrics.size(); ++k) {
        const auto& v = rows[i].metrics[k];
        const MetricValue e = error_of(i, k);
        // Appended piece by piece (GCC 12 warns falsely on long operator+ chains at -O3).
        md += ' ';
        md += v.value ? fixed(*v.value, 5) : std::string("-");
        if (e.value) {
          md += " (";
          md += fixed(100 * *e.value, 3);
          md += " %)";
        }
        md += " |";
      }
      md += "\n";
    }
  }
  if (!scatter_md.empty()) {
    md += "\n## Seed-to-seed scatter (mean +- sample standard deviation)\n\n| cases |";
    for (const auto& m : st.metrics) md += " " + m.text + " |";
    md += "\n|---|";
    for (size_t k = 0; k < st.metrics.size(); ++k) md += "---|";
    md += "\n" + scatter_md;
  }

  fs::create_directories(out_dir);
  write_file_atomically((fs::path(out_dir) / "study.csv").string(), csv, false);
  write_file_atomically((fs::path(out_dir) / "study.json").string(), doc.dump(2) + "\n", false);
  write_file_atomically((fs::path(out_dir) / "report.md").string(), md, false);
  return done;
}

}  // namespace pendular
