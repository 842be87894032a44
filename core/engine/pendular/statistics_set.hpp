#pragma once
// The statistics modules a scene names (its `statistics:` list), and what they
// produce for one state: timeseries cells, and a JSON report of every scalar and
// tensor (snapshots' *_statistics.json and `pendular sff --json`).
//
//   statistics:
//     - type: fabric
//     - type: independence
//       bands: 16
//     - sff            # a bare name: default parameters
//     - {type: force-fabric, every: 10}   # on every 10th row only (empty cells between)
#include <memory>
#include <string>
#include <vector>

#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace YAML {
class Node;
}

namespace pendular {

struct StatisticsSet {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<StatisticsModule>> modules;
  std::vector<long> every;  // rows of timeseries.csv between a module's samples
  bool empty() const { return modules.empty(); }
  // The timeseries.csv headers of the modules' columns ("name [unit]"); a dry scene
  // (`wet` false) leaves out the capillary columns, which could only be zero or empty.
  std::vector<std::string> headers(bool wet) const;
  std::vector<StatisticsResult> compute(const InteractionState& state) const;
  // "statistics module 'name' (built-in)" or "(from /abs/lib.so)": module k in sentences.
  std::string describe(size_t k) const;
  // The cells of row `row` (0-based) of timeseries.csv, aligned with headers(wet),
  // computing only the modules due on it; the cells of the others are empty, and so
  // is a cell whose value is undefined (not finite) at this row.
  std::vector<std::string> row_cells(const InteractionState& state, long row, bool wet) const;
  // {"module": name, scalars by name, tensors by name (3x3: nested arrays)} merged
  // into one object, plus "V", "N" and "source". Undefined (NaN) values are null: a
  // scalar, a tensor component, or a whole tensor where no component is defined.
  std::string json(const InteractionState& state, const std::vector<StatisticsResult>& results) const;
  // The tensors for the particles VTU's FieldData: those with every component finite
  // (an undefined one is null in the JSON and absent from the VTU).
  std::vector<NamedTensor> tensors(const std::vector<StatisticsResult>& results) const;

 private:
  // One module's result, checked against its columns.
  StatisticsResult compute_one(size_t k, const InteractionState& state) const;
};

// From the `statistics` node of a scene (a list; absent: no modules). `resolved`
// receives the list with every default filled in.
StatisticsSet make_statistics_set(const YAML::Node& list, const std::string& file, YAML::Node* resolved);
// Every registered module with its defaults (for `pendular sff`).
StatisticsSet all_statistics_modules();
// `every`, the key every statistics entry takes besides its module's own parameters
// (for `pendular plugins`): the module computes every Nth row of timeseries.csv.
ParameterSpec statistics_every_parameter();

}  // namespace pendular
