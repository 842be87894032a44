#include "independence.hpp"

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, Independence, "independence")

Independence::Independence(const ParameterSet& p)
    : bands_(static_cast<int>(p.integer("bands"))), sectors_(static_cast<int>(p.integer("sectors"))) {}

std::vector<ParameterSpec> Independence::parameters() {
  return {ParameterSpec::integer("bands").defaults_to(20.0).at_least(1).at_most(1000).described(
              "bands of the equal-area partition, equal in cos(polar angle about z)"),
          ParameterSpec::integer("sectors").defaults_to(40.0).at_least(1).at_most(2000).described(
              "equal azimuth sectors per band")};
}

std::vector<StatisticsColumn> Independence::columns() const { return {{"zeta_cont", ""}, {"zeta_cap", "", true, true}}; }

StatisticsResult Independence::compute(const InteractionState& state) const {
  const SampleSets& s = directional_samples(state);
  const SpherePartition cells(bands_, sectors_);
  StatisticsResult r;
  r.scalars = {independence_coefficient(s.contact, cells), independence_coefficient(s.capillary, cells)};
  return r;
}

}  // namespace pendular::statistics
