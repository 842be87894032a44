#pragma once
// timeseries.csv of `pendular run`: its columns, its rows, and write errors as
// failures. A cell whose quantity is undefined at that row (a ratio over no bridges,
// a relative error against a zero) is empty, never `nan`; a dry scene has no
// capillary columns (they could only be zero).
#include <cstdio>
#include <string>
#include <vector>

#include "pendular/measurements.hpp"
#include "pendular/simulation.hpp"
#include "pendular/statistics_set.hpp"

namespace pendular {

// A number as a cell: %.10g, empty where it is not finite (undefined).
std::string csv_cell(double v);

// The base columns and the statistics modules' columns, for a wet or a dry scene.
std::vector<std::string> timeseries_columns(bool wet, const StatisticsSet& statistics);
// Refuses (InputError) a statistics module's column whose name another column has (the
// state's or another module's) or that a CSV header cannot hold, naming the module and
// the library it came from (timeseries_columns calls it).
void check_statistics_columns(const StatisticsSet& statistics);

// What one row holds besides the simulation's own state.
struct TimeseriesRowInputs {
  const std::string& stage;
  double axial_strain = 0.0, volumetric_strain = 0.0, inertial_number = 0.0;
};

// Row `row` (0-based) for the current state; `state` is the state's interactions
// (Eq. 4 and the statistics modules); aligned with timeseries_columns().
std::string timeseries_row(const Simulation& sim, const StateMeasures& m, const InteractionState& state,
                           const TimeseriesRowInputs& in, const StatisticsSet& statistics, long row);

class TimeseriesWriter {
 public:
  // A new file with the header of `columns` (an old one is replaced).
  static TimeseriesWriter start(const std::string& path, const std::vector<std::string>& columns);
  // An existing file cut back to its header and first `rows` rows (those a checkpoint
  // recorded; rows written after it are written again). RunError when the file is
  // missing, shorter, or its header is not `columns` (written by another version).
  static TimeseriesWriter resume(const std::string& path, const std::vector<std::string>& columns, long rows);
  // The checks of resume(), writing nothing (--check --resume).
  static void check_resumable(const std::string& path, const std::vector<std::string>& columns, long rows);
  ~TimeseriesWriter();
  TimeseriesWriter(TimeseriesWriter&& o) noexcept;
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  void append(const std::string& row);  // one line, without its newline
  long rows() const { return rows_; }
  // Flushes and fsyncs; RunError naming the file for any write error so far.
  void sync();

 private:
  TimeseriesWriter(const std::string& path, long rows);
  std::string path_;
  std::FILE* file_ = nullptr;
  long rows_ = 0;
};

}  // namespace pendular
