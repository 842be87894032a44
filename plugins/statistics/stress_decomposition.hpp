#pragma once
// `stress-decomposition`: the internal stress of Eq. (4) split into its contact and
// capillary parts (the contact part again into particle-pair and particle-wall
// terms), beside the boundary stress and their difference; the principal values and
// directions of the total, contact and capillary parts (of their symmetric parts:
// Eq. 4 is not symmetrised), and the angle of the major direction from z.
#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular::statistics {

class StressDecomposition : public StatisticsModule {
 public:
  explicit StressDecomposition(const ParameterSet&) {}
  static std::string summary() {
    return "internal stress, Eq. (4), split into contact and capillary parts, against the boundary stress";
  }
  static std::vector<ParameterSpec> parameters() { return {}; }
  std::vector<StatisticsColumn> columns() const override;
  StatisticsResult compute(const InteractionState& state) const override;
};

}  // namespace pendular::statistics
