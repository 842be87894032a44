#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "pendular/verification.hpp"
#include "checks.hpp"
#include "pendular/error.hpp"

namespace pendular::verification {

void Suite::check_close(const std::string& id, double measured, double reference, double tolerance,
                        const std::string& unit, const std::string& note) {
  if (!wanted(id)) return;
  const bool ok = std::isfinite(measured) && std::fabs(measured - reference) <= tolerance;
  checks_.push_back({id, ok, measured, reference, tolerance, unit, note});
  spdlog::log(ok ? spdlog::level::info : spdlog::level::err, "{} {}: measured {:.6g}, reference {:.6g}, tolerance {:.3g} {}", ok ? "PASS" : "FAIL",
                                      id, measured, reference, tolerance, unit);
}

void Suite::check_below(const std::string& id, double measured, double bound, const std::string& unit,
                        const std::string& note) {
  if (!wanted(id)) return;
  const bool ok = std::isfinite(measured) && std::fabs(measured) <= bound;
  checks_.push_back({id, ok, measured, 0.0, bound, unit, note});
  spdlog::log(ok ? spdlog::level::info : spdlog::level::err, "{} {}: measured {:.6g}, bound {:.6g} {}", ok ? "PASS" : "FAIL", id, measured,
                                      bound, unit);
}

void Suite::check_true(const std::string& id, bool ok, const std::string& note) {
  if (!wanted(id)) return;
  checks_.push_back({id, ok, ok ? 1.0 : 0.0, 1.0, 0.0, "", note});
  spdlog::log(ok ? spdlog::level::info : spdlog::level::err, "{} {}: {}", ok ? "PASS" : "FAIL", id, note);
}

void Suite::section(const std::string& title, const std::string& markdown) { sections_.emplace_back(title, markdown); }

std::string Suite::write_csv(const std::string& name, const std::vector<std::string>& header,
                             const std::vector<std::vector<double>>& rows) {
  const auto dir = std::filesystem::path(out_dir_) / "data";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream f(path);
  for (size_t i = 0; i < header.size(); ++i) f << (i ? "," : "") << header[i];
  f << "\n" << std::setprecision(12);
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) f << (i ? "," : "") << r[i];
    f << "\n";
  }
  return path.string();
}

void Suite::plot(const std::string& png_name, const std::string& python_script) {
  const auto dir = std::filesystem::path(out_dir_);
  const auto script = dir / "data" / (png_name + ".py");
  std::filesystem::create_directories(script.parent_path());
  {
    std::ofstream f(script);
    f << "import matplotlib\nmatplotlib.use('Agg')\nimport matplotlib.pyplot as plt\nimport csv, math, os\n"
      << "OUT = " << std::quoted(dir.string()) << "\n"
      << "def load(name):\n    with open(os.path.join(OUT, 'data', name)) as f:\n"
      << "        r = list(csv.reader(f))\n    h = r[0]\n"
      << "    return {k: [float(row[i]) for row in r[1:]] for i, k in enumerate(h)}\n"
      << python_script << "\n"
      << "plt.savefig(os.path.join(OUT, " << std::quoted(png_name) << "), dpi=120, bbox_inches='tight')\n";
  }
  // Debian's interpreter, which has python3-matplotlib (a pyenv python3 on PATH may not).
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " " + script.string() + " > " + (dir / "data" / (png_name + ".log")).string() + " 2>&1";
  if (std::system(cmd.c_str()) == 0) {
    plots_.push_back(png_name);
  } else {
    spdlog::warn("plot {} was not made (python3 with matplotlib missing?), see {}", png_name,
                 (dir / "data" / (png_name + ".log")).string());
    plots_.push_back(png_name + " (not made: see data/" + png_name + ".log)");
  }
}

int Suite::write_outputs() const {
  std::filesystem::create_directories(out_dir_);
  int failed = 0;
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : checks_) {
    failed += c.passed ? 0 : 1;
    checks.push_back({{"id", c.id}, {"passed", c.passed}, {"measured", c.measured}, {"reference", c.reference},
                      {"tolerance", c.tolerance}, {"unit", c.unit}, {"note", c.note}});
  }
  nlohmann::json j{{"checks", checks},
                   {"passed", static_cast<int>(checks_.size()) - failed},
                   {"failed", failed},
                   {"quick", quick_}};
  std::ofstream(std::filesystem::path(out_dir_) / "verification.json") << j.dump(2) << "\n";

  std::ofstream md(std::filesystem::path(out_dir_) / "report.md");
  md << "# Pendular verification report\n\n"
     << (quick_ ? "Run with `--quick` (reduced resolution).\n\n" : "Full resolution.\n\n")
     << "**" << checks_.size() - failed << " passed, " << failed << " failed.**\n\n"
     << "| check | result | measured | reference | tolerance | unit | note |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : checks_) {
    md << "| `" << c.id << "` | " << (c.passed ? "pass" : "**FAIL**") << " | " << std::setprecision(6) << c.measured
       << " | " << c.reference << " | " << c.tolerance << " | " << c.unit << " | " << c.note << " |\n";
  }
  for (const auto& [title, text] : sections_) md << "\n## " << title << "\n\n" << text << "\n";
  if (!plots_.empty()) {
    md << "\n## Plots\n\n";
    for (const auto& p : plots_) md << "- " << (p.find(' ') == std::string::npos ? "![" + p + "](" + p + ")" : p) << "\n";
  }
  return failed;
}

int run_suite(const std::string& out_dir, bool quick, const std::string& filter) {
  // A group runs when one of the id prefixes it records and the filter are prefixes of
  // one another ("contact" and "contact.hertz-mindlin.peak-overlap" both select the
  // engine group's contact.hertz-mindlin checks); the suite then keeps only the ids
  // that start with the filter.
  auto compatible = [&](const std::string& p) { return p.rfind(filter, 0) == 0 || filter.rfind(p, 0) == 0; };
  auto selected = [&](const CheckGroup& g) {
    return filter.empty() || std::any_of(g.records.begin(), g.records.end(), compatible);
  };
  std::vector<std::string> areas;
  bool any = false;
  for (const auto& g : check_groups()) {
    any = any || selected(g);
    for (const auto& p : g.records) {
      const std::string area = p.substr(0, p.find('.'));
      if (std::find(areas.begin(), areas.end(), area) == areas.end()) areas.push_back(area);
    }
  }
  std::string prefixes;
  for (const auto& a : areas) prefixes += (prefixes.empty() ? "" : ", ") + a;
  const std::string allowed = "allowed: a prefix of a check id, starting with one of " + prefixes + ".";
  if (!any) throw InputError("--only '" + filter + "' selects no check; " + allowed);
  Suite suite(out_dir, quick, filter);
  std::filesystem::create_directories(out_dir);
  int groups = 0;
  for (const auto& g : check_groups()) {
    if (!selected(g)) continue;
    spdlog::info("verification group {}", g.prefix);
    ++groups;
    g.run(suite);
  }
  // A prefix that names a group but none of its ids ("bridge.toroidal.nonsense").
  if (suite.checks().empty())
    throw InputError("--only '" + filter + "' matches no check id of the groups it ran; " + allowed);
  const int failed = suite.write_outputs();
  spdlog::info("verification: {} checks in {} groups, {} failed; report in {}/report.md", suite.checks().size(),
               groups, failed, out_dir);
  std::printf("%zu passed, %d failed\n", suite.checks().size() - failed, failed);
  return failed == 0 && !suite.checks().empty() ? 0 : 1;
}

}  // namespace pendular::verification
