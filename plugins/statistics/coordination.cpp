#include "coordination.hpp"

#include "directional_statistics.hpp"
#include "pendular/registry.hpp"

namespace pendular::statistics {

PENDULAR_REGISTER_PLUGIN(StatisticsModule, CoordinationModule, "coordination")

std::vector<StatisticsColumn> CoordinationModule::columns() const {
  return {{"omega_s", "", false},       {"omega_w", "", false},       {"omega_s_nonrattler", ""},
          {"omega_w_nonrattler", "", true, true},   {"rattler_fraction", ""}};
}

StatisticsResult CoordinationModule::compute(const InteractionState& state) const {
  const Coordination c = coordination(state);
  StatisticsResult r;
  r.scalars = {c.omega_s, c.omega_w, c.omega_s_nonrattler, c.omega_w_nonrattler, c.rattler_fraction};
  return r;
}

}  // namespace pendular::statistics
