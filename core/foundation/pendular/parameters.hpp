#pragma once
// Parameter declarations: every plugin declares its parameters (name, unit, default,
// valid range, help). The same table drives YAML parsing, `--set` overrides, error
// messages, `pendular plugins` and config.resolved.yaml.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace YAML {
class Node;
}

namespace pendular {

enum class ParameterType { real, integer, choice, boolean, text };

struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::real;
  std::string unit = "1";                   // dimension symbol, see units.hpp
  std::optional<std::string> default_text;  // empty: the parameter is required (unless optional)
  // An optional parameter has no default: when the key is absent the set does not hold
  // it (ParameterSet::has), so "not given" is never a number a user could type.
  bool optional = false;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: the bound itself is excluded
  bool max_open = false;
  std::vector<std::string> choices;
  std::string help;

  static ParameterSpec real(std::string name, std::string unit);
  static ParameterSpec integer(std::string name);
  static ParameterSpec choice(std::string name, std::vector<std::string> choices);
  static ParameterSpec boolean(std::string name);
  static ParameterSpec text(std::string name);

  ParameterSpec& defaults_to(double v);
  ParameterSpec& defaults_to(std::string v);
  ParameterSpec& defaults_to(const char* v) { return defaults_to(std::string(v)); }
  ParameterSpec& defaults_to(bool v);
  ParameterSpec& at_least(double v) { min = v; min_open = false; return *this; }
  ParameterSpec& above(double v) { min = v; min_open = true; return *this; }
  ParameterSpec& at_most(double v) { max = v; max_open = false; return *this; }
  ParameterSpec& below(double v) { max = v; max_open = true; return *this; }
  ParameterSpec& described(std::string h) { help = std::move(h); return *this; }
  ParameterSpec& optional_key() { optional = true; return *this; }
  // "default 0.5", "optional" or "required", for `pendular plugins`.
  std::string default_description() const;

  // "a number in Pa in (0, inf)", "one of gsl, paper", ...
  std::string allowed() const;
  std::string range_text() const;
};

using ParameterValue = std::variant<double, long long, std::string, bool>;

class ParameterSet {
 public:
  double real(const std::string& name) const;
  long long integer(const std::string& name) const;
  const std::string& choice(const std::string& name) const;
  const std::string& text(const std::string& name) const { return choice(name); }
  bool boolean(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  // The value of an optional real parameter, empty when the key was not given.
  std::optional<double> optional_real(const std::string& name) const {
    return has(name) ? std::optional<double>(real(name)) : std::nullopt;
  }
  void set(const std::string& name, ParameterValue v) { values_[name] = std::move(v); }
  const std::map<std::string, ParameterValue>& values() const { return values_; }
  // Value as text with its unit, for config.resolved.yaml and JSON.
  std::string to_text(const std::string& name) const;

 private:
  const ParameterValue& get(const std::string& name) const;
  std::map<std::string, ParameterValue> values_;
};

// Where a value came from, for error messages: "scene.yaml:12: bridge.suction".
struct InputLocation {
  std::string file;  // empty for command-line input
  int line = 0;      // 1-based; 0 when unknown
  std::string path;  // dotted YAML path or flag name
  std::string describe() const;
};

// Where a node of a scene came from: its file and line, or, for a scalar that a `--set`
// override created (it has no position in any file), the flag: "--set bridge.suction".
InputLocation locate(const std::string& file, const YAML::Node& node, const std::string& path);

// A number as the user reads it in the value's own scale ("1e-06", "0.073", "inf"),
// for ranges and values in error sentences.
std::string number_text(double v);

// Parses and validates one value; throws InputError naming `where`.
ParameterValue parse_parameter_value(const ParameterSpec& spec, const std::string& text,
                                     const InputLocation& where);

// Parses a YAML map against `specs`: refuses unknown keys (except `reserved`), wrong
// types, out-of-range values and missing required keys. `path` is the dotted path of
// the map itself ("bridge").
ParameterSet parse_parameters(const std::vector<ParameterSpec>& specs, const YAML::Node& node,
                              const std::string& file, const std::string& path,
                              const std::vector<std::string>& reserved = {});

// Defaults with `key=value` overrides (the `--set` flag of `pendular bridge`).
ParameterSet parse_parameter_overrides(const std::vector<ParameterSpec>& specs,
                                       const std::vector<std::string>& assignments,
                                       const std::string& flag);

}  // namespace pendular
