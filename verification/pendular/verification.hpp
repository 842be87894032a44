#pragma once
// The verification suite behind `pendular verify`: analytical references and
// cross-checks, one group of checks per area, written to report.md,
// verification.json and plots.
#include <functional>
#include <string>
#include <vector>

namespace pendular::verification {

struct Check {
  std::string id;  // dotted, starting with the plugin kind or area
  bool passed = false;
  double measured = 0.0;
  double reference = 0.0;
  double tolerance = 0.0;
  std::string unit;
  std::string note;
};

class Suite {
 public:
  // filter: record only the checks whose id starts with it (empty: all), --only.
  Suite(std::string out_dir, bool quick, std::string filter = "")
      : out_dir_(std::move(out_dir)), quick_(quick), filter_(std::move(filter)) {}
  bool quick() const { return quick_; }
  const std::string& out_dir() const { return out_dir_; }

  // Records a check: passed when |measured - reference| <= tolerance.
  void check_close(const std::string& id, double measured, double reference, double tolerance,
                   const std::string& unit, const std::string& note);
  // Records a check of an error or a count against its bound: passed when |measured|
  // <= bound, written as reference 0 and tolerance `bound`, so that every check of
  // verification.json passes exactly when |measured - reference| <= tolerance (the
  // bound as the reference with tolerance 0 read as failed to such a rule: CLI audit).
  void check_below(const std::string& id, double measured, double bound, const std::string& unit,
                   const std::string& note);
  void check_true(const std::string& id, bool ok, const std::string& note);

  // Free text for report.md, under a section heading.
  void section(const std::string& title, const std::string& markdown);
  // A CSV file under out_dir/data/ (returns its path).
  std::string write_csv(const std::string& name, const std::vector<std::string>& header,
                        const std::vector<std::vector<double>>& rows);
  // A PNG plot made by a matplotlib script (run with Debian's python3); recorded in
  // the report, or a note if matplotlib is missing.
  void plot(const std::string& png_name, const std::string& python_script);

  const std::vector<Check>& checks() const { return checks_; }
  int write_outputs() const;  // report.md + verification.json; returns failed count

 private:
  bool wanted(const std::string& id) const { return filter_.empty() || id.rfind(filter_, 0) == 0; }

  std::string out_dir_;
  bool quick_;
  std::string filter_;
  std::vector<Check> checks_;
  std::vector<std::pair<std::string, std::string>> sections_;
  std::vector<std::string> plots_;
};

// Runs every check group that records a check whose id starts with `filter` (empty:
// all) and keeps only those checks. Returns the exit code: 0 if every check passed, 1
// otherwise; a filter that matches no check id is bad input.
int run_suite(const std::string& out_dir, bool quick, const std::string& filter);

}  // namespace pendular::verification
