#pragma once
// The check groups of the suite. Each group is a function in its own file.
#include <string>
#include <vector>

#include "pendular/verification.hpp"

namespace pendular::verification {

struct CheckGroup {
  std::string prefix;  // id prefix of its checks, for --only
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
