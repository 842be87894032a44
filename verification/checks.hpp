#pragma once
// The check groups of the suite. Each group is a function in its own file.
#include <string>
#include <vector>

#include "pendular/verification.hpp"

namespace pendular::verification {

struct CheckGroup {
  std::string prefix;  // the group's name (log lines)
  // Id prefixes of every check it records, for --only: some groups record checks of
  // another area (the engine group's sliding sphere is a contact.hertz-mindlin check,
  // the sff group's DEM sample a statistics.stress-decomposition one), so that the
  // group's name alone would miss them.
  std::vector<std::string> records;
  void (*run)(Suite&);
};

const std::vector<CheckGroup>& check_groups();

void bridge_checks(Suite& suite);
void contact_checks(Suite& suite);
void integrator_checks(Suite& suite);
void local_damping_checks(Suite& suite);  // called by integrator_checks
void cvode_integrator_checks(Suite& suite);  // called by integrator_checks
void engine_checks(Suite& suite);
void statistics_checks(Suite& suite);
void sff_checks(Suite& suite);

}  // namespace pendular::verification
