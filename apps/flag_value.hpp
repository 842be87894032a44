#pragma once
// A command-line flag's value read by a parameter table's rules (ParameterSpec): the
// flag accepts and refuses exactly what the scene's key does (units, integers written
// as 1e3, ranges), and a refusal is the program's one sentence naming the flag, the
// value and what is allowed, never CLI11's "Could not convert". Shared by the
// subcommands (bridge: --r1, --curve, ...; sff: --bands, --sectors).
#include <string>
#include <variant>

#include "pendular/parameters.hpp"

namespace pendular::app {

inline ParameterValue flag_parameter(const std::string& flag, const std::string& text, ParameterSpec spec) {
  spec.name = flag;
  return parse_parameter_value(spec, text, InputLocation{"", 0, flag});
}
inline double flag_value(const std::string& flag, const std::string& text, const ParameterSpec& spec) {
  return std::get<double>(flag_parameter(flag, text, spec));
}
inline long long flag_integer(const std::string& flag, const std::string& text, const ParameterSpec& spec) {
  return std::get<long long>(flag_parameter(flag, text, spec));
}

}  // namespace pendular::app
