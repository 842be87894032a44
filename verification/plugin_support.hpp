#pragma once
// Small helpers of the check groups that drive plugins directly: a plugin created by
// name through the registry, as a scene creates it, and a number for a note.
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "pendular/parameters.hpp"
#include "pendular/registry.hpp"

namespace pendular::verification {

template <class Interface>
std::unique_ptr<Interface> plugin_by_name(const std::string& name, const std::vector<std::string>& sets = {}) {
  const auto& reg = Registry::global();
  return reg.create<Interface>(name,
                               parse_parameter_overrides(reg.info(Interface::kind, name).parameters, sets, "--set"));
}

inline std::string num(double x, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << x;
  return s.str();
}

}  // namespace pendular::verification
