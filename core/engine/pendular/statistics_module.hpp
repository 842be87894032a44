#pragma once
// The statistics slot: a module that turns one state (InteractionState) into scalars
// for timeseries.csv and tensors for the snapshots. Modules are chosen by name in the
// `statistics:` list of a scene; a scene that names none never builds an
// InteractionState. They sample on the rows of timeseries.csv and at every snapshot.
#include <string>
#include <vector>

#include "pendular/interaction_state.hpp"
#include "pendular/plugin.hpp"

namespace pendular {

struct StatisticsColumn {
  std::string name;        // as in timeseries.csv and `pendular sff --json`
  std::string unit;        // SI; empty for a pure number
  bool timeseries = true;  // false: a quantity the base columns already hold (JSON only)
  bool capillary = false;  // true: about capillary bridges only (a dry scene's timeseries.csv leaves it out)
};

struct NamedTensor {
  std::string name;
  std::vector<int> shape;     // {3, 3} or {3, 3, 3, 3}
  std::vector<double> values; // row-major
};

struct StatisticsResult {
  std::vector<double> scalars;  // aligned with columns(); NaN where undefined (an empty cell)
  std::vector<NamedTensor> tensors;
};

class StatisticsModule : public Plugin {
 public:
  static constexpr const char* kind = "statistics";
  virtual std::vector<StatisticsColumn> columns() const = 0;
  virtual StatisticsResult compute(const InteractionState& state) const = 0;
};

// A 3x3 tensor as a NamedTensor.
NamedTensor named_tensor(const std::string& name, const Tensor3& t);

}  // namespace pendular
