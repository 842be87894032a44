#include "checks.hpp"

namespace pendular::verification {

const std::vector<CheckGroup>& check_groups() {
  static const std::vector<CheckGroup> groups = {
      {"bridge", {"bridge"}, &bridge_checks},
      {"contact", {"contact"}, &contact_checks},
      {"integrator", {"integrator"}, &integrator_checks},
      {"engine", {"engine", "integrator.velocity-verlet.energy-drift", "contact.hertz-mindlin"}, &engine_checks},
      {"statistics", {"statistics"}, &statistics_checks},
      {"sff", {"sff", "statistics.stress-decomposition"}, &sff_checks},
  };
  return groups;
}

}  // namespace pendular::verification
