#pragma once
// `fabric`: the moment tensors N^s, N^w of the contact and water-bridge directions
// and their direction tensors D^s, D^w, Eqs. (17)-(20), with the degrees of
// anisotropy D_11 - D_33 along the loading axis, and the principal values and
// directions of D^s and D^w.
#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular::statistics {

class Fabric : public StatisticsModule {
 public:
  explicit Fabric(const ParameterSet&) {}
  static std::string summary() { return "fabric tensors N^s, N^w and direction tensors D^s, D^w, Eqs. (17)-(20)"; }
  static std::vector<ParameterSpec> parameters() { return {}; }
  std::vector<StatisticsColumn> columns() const override;
  StatisticsResult compute(const InteractionState& state) const override;
};

}  // namespace pendular::statistics
