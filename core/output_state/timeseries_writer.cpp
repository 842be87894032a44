#include "pendular/timeseries_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <utility>

#include "pendular/atomic_file.hpp"
#include "pendular/checkpoint.hpp"
#include "pendular/error.hpp"
#include "pendular/internal_stress.hpp"
#include "pendular/registry.hpp"

namespace pendular {
namespace {

const std::vector<std::string> kStateColumns = {
    "time [s]", "step", "stage", "axial_strain", "volumetric_strain", "void_ratio", "sigma_a [Pa]", "sigma_r [Pa]",
    "p [Pa]", "q [Pa]", "sigma_xx [Pa]", "sigma_yy [Pa]", "sigma_zz [Pa]",
    "stress_contact_xx [Pa]", "stress_contact_yy [Pa]", "stress_contact_zz [Pa]", "stress_contact_xy [Pa]",
    "stress_contact_xz [Pa]", "stress_contact_yz [Pa]"};
const std::vector<std::string> kCapillaryStressColumns = {
    "stress_capillary_xx [Pa]", "stress_capillary_yy [Pa]", "stress_capillary_zz [Pa]", "stress_capillary_xy [Pa]",
    "stress_capillary_xz [Pa]", "stress_capillary_yz [Pa]"};

constexpr std::pair<int, int> kComponents[6] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};

std::string header_line(const std::vector<std::string>& columns) {
  std::string h;
  for (size_t c = 0; c < columns.size(); ++c) {
    if (c) h.push_back(',');
    h += columns[c];
  }
  return h;
}

}  // namespace

std::string csv_cell(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

namespace {
// The state's own columns (before the statistics modules'), of a wet or a dry scene.
std::vector<std::string> state_columns(bool wet) {
  std::vector<std::string> c = kStateColumns;
  if (wet) c.insert(c.end(), kCapillaryStressColumns.begin(), kCapillaryStressColumns.end());
  c.insert(c.end(), {"p_contact [Pa]", "q_contact [Pa]"});
  if (wet) c.insert(c.end(), {"p_capillary [Pa]", "q_capillary [Pa]"});
  c.push_back("omega_s");
  if (wet) c.push_back("omega_w");
  c.push_back("n_contacts");
  if (wet) c.push_back("n_bridges");
  c.insert(c.end(), {"inertial_number", "unbalanced_force_ratio", "kinetic_energy [J]"});
  return c;
}
}  // namespace

std::vector<std::string> timeseries_columns(bool wet, const StatisticsSet& statistics) {
  check_statistics_columns(statistics);
  std::vector<std::string> c = state_columns(wet);
  for (const auto& h : statistics.headers(wet)) c.push_back(h);
  return c;
}

void check_statistics_columns(const StatisticsSet& statistics) {
  // A column is found by its name (pendular study's metrics, a user's script): a name
  // two columns share gives the first one's values, and a comma, quote or line break in
  // a name shifts every cell after it. Checked against a wet scene's columns, so that
  // the same set of modules is refused or accepted dry and wet.
  const auto bare = [](const std::string& header) { return header.substr(0, header.find(" [")); };
  std::vector<std::pair<std::string, std::string>> taken;  // name, whose
  for (const auto& h : state_columns(true)) taken.emplace_back(bare(h), "the state's columns");
  for (size_t k = 0; k < statistics.modules.size(); ++k) {
    const std::string& module = statistics.names[k];
    const std::string who = statistics.describe(k);
    for (const auto& col : statistics.modules[k]->columns()) {
      const bool bad_text = col.name.empty() || col.name.find_first_of(",\"\r\n[]") != std::string::npos ||
                            col.name.front() == ' ' || col.name.back() == ' ' ||
                            col.unit.find_first_of(",\"\r\n[]") != std::string::npos;
      if (bad_text)
        throw InputError(who + " names a column '" + col.name + (col.unit.empty() ? "" : " [" + col.unit + "]") +
                         "' that a CSV header cannot hold; allowed: a non-empty name and unit without commas, quotes, "
                         "brackets, line breaks or spaces at its ends.");
      if (!col.timeseries) continue;  // JSON only: a quantity the state's columns hold, by design under their name
      for (const auto& [name, whose] : taken)
        if (name == col.name)
          throw InputError(who + " names a column '" + col.name + "' that " + whose +
                           " already has; allowed: a name no other column of timeseries.csv has.");
      taken.emplace_back(col.name, "statistics module '" + module + "'");
    }
  }
}

std::string timeseries_row(const Simulation& sim, const StateMeasures& m, const InteractionState& state,
                           const TimeseriesRowInputs& in, const StatisticsSet& statistics, long row) {
  const bool wet = sim.wet();
  const StressParts parts = stress_parts(state);
  const Tensor3 contact = parts.contact(), capillary = parts.capillary;
  // Appended cell by cell (GCC 12 warns falsely on long operator+ chains at -O3).
  std::string line;
  auto cell = [&line](const std::string& v) {
    if (!line.empty()) line.push_back(',');
    line.append(v);
  };
  cell(csv_cell(sim.time()));
  cell(std::to_string(sim.step_count()));
  cell(in.stage);
  for (double v : {in.axial_strain, in.volumetric_strain, m.void_ratio, m.sigma_a, m.sigma_r, m.p, m.q, m.sigma[0],
                   m.sigma[1], m.sigma[2]})
    cell(csv_cell(v));
  for (auto [a, b] : kComponents) cell(csv_cell(contact[a][b]));
  if (wet)
    for (auto [a, b] : kComponents) cell(csv_cell(capillary[a][b]));
  cell(csv_cell(mean_of(contact)));
  cell(csv_cell(deviator_of(contact)));
  if (wet) {
    cell(csv_cell(mean_of(capillary)));
    cell(csv_cell(deviator_of(capillary)));
  }
  cell(csv_cell(m.omega_s));
  if (wet) cell(csv_cell(m.omega_w));
  cell(std::to_string(m.contacts));
  if (wet) cell(std::to_string(m.bridges));
  for (double v : {in.inertial_number, m.unbalanced_force_ratio, m.kinetic_energy}) cell(csv_cell(v));
  if (!statistics.empty())
    for (const auto& v : statistics.row_cells(state, row, wet)) cell(v);
  return line;
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, long rows) : path_(path), rows_(rows) {
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw RunError("cannot append to " + path + ": " + std::strerror(errno));
}

TimeseriesWriter::TimeseriesWriter(TimeseriesWriter&& o) noexcept
    : path_(std::move(o.path_)), file_(std::exchange(o.file_, nullptr)), rows_(o.rows_) {}

TimeseriesWriter::~TimeseriesWriter() {
  if (file_) std::fclose(file_);
}

TimeseriesWriter TimeseriesWriter::start(const std::string& path, const std::vector<std::string>& columns) {
  write_file_atomically(path, header_line(columns) + "\n", true);
  return TimeseriesWriter(path, 0);
}

namespace {
// The header and the first `rows` rows of `path`, checked.
std::string kept_lines(const std::string& path, const std::vector<std::string>& columns, long rows) {
  std::ifstream in(path);
  if (!in) throw RunError("--resume: " + path + " is missing; the run cannot be continued");
  std::string text, line;
  long lines = 0;
  while (lines < rows + 1 && std::getline(in, line)) {
    if (lines == 0 && line != header_line(columns))
      throw RunError("--resume: the header of " + path +
                     " is not the one this run writes (another version of pendular, or another scene); "
                     "the run cannot be continued");
    text += line + "\n";
    ++lines;
  }
  if (lines < rows + 1)
    throw RunError("--resume: " + path + " has fewer rows than the checkpoint recorded (" + std::to_string(rows) + ")");
  return text;
}
}  // namespace

void TimeseriesWriter::check_resumable(const std::string& path, const std::vector<std::string>& columns, long rows) {
  kept_lines(path, columns, rows);
}

TimeseriesWriter TimeseriesWriter::resume(const std::string& path, const std::vector<std::string>& columns, long rows) {
  write_file_atomically(path, kept_lines(path, columns, rows), true);
  return TimeseriesWriter(path, rows);
}

void TimeseriesWriter::append(const std::string& row) {
  std::fputs(row.c_str(), file_);
  std::fputc('\n', file_);
  ++rows_;
}

void TimeseriesWriter::sync() {
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_) || ::fsync(::fileno(file_)) != 0)
    throw RunError("cannot write " + path_ + ": " + (errno ? std::strerror(errno) : "write error") +
                   "; its rows since the last checkpoint are lost (--resume writes them again once the cause is fixed)");
}

}  // namespace pendular
