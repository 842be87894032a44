#include "checks.hpp"

namespace pendular::verification {

const std::vector<CheckGroup>& check_groups() {
  static const std::vector<CheckGroup> groups = {
      {"bridge", &bridge_checks},
      {"contact", &contact_checks},
      {"integrator", &integrator_checks},
      {"engine", &engine_checks},
      {"statistics", &statistics_checks},
      {"sff", &sff_checks},
  };
  return groups;
}

}  // namespace pendular::verification
