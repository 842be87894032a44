#pragma once
// `coordination`: solid and water-bridge coordination numbers (omega_s, omega_w:
// 2 x pairs / N), also among non-rattlers (particles with at least 2 contacts), and
// the rattler fraction.
#include "pendular/parameters.hpp"
#include "pendular/statistics_module.hpp"

namespace pendular::statistics {

class CoordinationModule : public StatisticsModule {
 public:
  explicit CoordinationModule(const ParameterSet&) {}
  static std::string summary() {
    return "coordination numbers omega_s, omega_w, with and without rattlers (< 2 contacts), rattler fraction";
  }
  static std::vector<ParameterSpec> parameters() { return {}; }
  std::vector<StatisticsColumn> columns() const override;
  StatisticsResult compute(const InteractionState& state) const override;
};

}  // namespace pendular::statistics
