#include "pendular/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pendular/error.hpp"
#include "pendular/node_origins.hpp"
#include "pendular/units.hpp"

namespace pendular {

std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

InputLocation locate(const std::string& file, const YAML::Node& node, const std::string& path) {
  // A node of a scene's base file (or one the program made in place of one written
  // there) names that file.
  if (const std::optional<NodeOrigin> o = remembered_origin(node)) return InputLocation{o->file, o->line, path};
  // Only values and keys come from `--set`; a map without a position may also be one
  // the program made (a missing section filled with defaults): name the file then.
  if (node.IsDefined() && node.IsScalar() && node.Mark().is_null() && !file.empty())
    return InputLocation{"", 0, "--set " + path};
  return InputLocation{file, node.IsDefined() && !node.Mark().is_null() ? node.Mark().line + 1 : 0, path};
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

ParameterSpec ParameterSpec::real(std::string name, std::string unit) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = ParameterType::real;
  s.unit = std::move(unit);
  return s;
}
ParameterSpec ParameterSpec::integer(std::string name) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = ParameterType::integer;
  return s;
}
ParameterSpec ParameterSpec::choice(std::string name, std::vector<std::string> choices) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = ParameterType::choice;
  s.choices = std::move(choices);
  return s;
}
ParameterSpec ParameterSpec::boolean(std::string name) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = ParameterType::boolean;
  return s;
}
ParameterSpec ParameterSpec::text(std::string name) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = ParameterType::text;
  return s;
}

ParameterSpec& ParameterSpec::defaults_to(double v) {
  default_text = number_text(v);
  return *this;
}
ParameterSpec& ParameterSpec::defaults_to(std::string v) {
  default_text = std::move(v);
  return *this;
}
ParameterSpec& ParameterSpec::defaults_to(bool v) {
  default_text = v ? "true" : "false";
  return *this;
}

std::string ParameterSpec::range_text() const {
  return std::string(min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) +
         (max_open ? ")" : "]");
}

std::string ParameterSpec::allowed() const {
  switch (type) {
    case ParameterType::real: {
      std::string s = "a number";
      if (unit != "1") s += " in " + unit;
      s += " in " + range_text();
      const auto suffixes = accepted_suffixes(unit);
      if (suffixes.size() > 1) {
        s += " (units ";
        for (size_t i = 0; i < suffixes.size(); ++i) s += (i ? ", " : "") + suffixes[i];
        s += ")";
      }
      return s;
    }
    case ParameterType::integer: {
      // An unbounded end is the largest integer a value may hold (9e15: beyond it a
      // double no longer holds every integer), not "inf", which no integer reaches.
      ParameterSpec bounded = *this;
      if (bounded.max > 9.0e15) bounded.max = 9.0e15, bounded.max_open = false;
      if (bounded.min < -9.0e15) bounded.min = -9.0e15, bounded.min_open = false;
      return "an integer in " + bounded.range_text();
    }
    case ParameterType::choice: {
      std::string s = "one of ";
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s;
    }
    case ParameterType::boolean:
      return "true or false";
    case ParameterType::text:
      return "a text";
  }
  return "";
}

std::string ParameterSpec::default_description() const {
  if (default_text) return "default " + (default_text->empty() ? std::string("''") : *default_text);
  return optional ? "optional" : "required";
}

std::string InputLocation::describe() const {
  std::string s;
  if (!file.empty()) s += file + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
  s += path;
  return s;
}

ParameterValue parse_parameter_value(const ParameterSpec& spec, const std::string& text,
                                     const InputLocation& where) {
  auto refuse = [&](const std::string& why) -> InputError {
    return InputError(where.describe() + " = '" + text + "' is refused (" + why + "); allowed: " +
                      spec.allowed() + ".");
  };
  auto check_range = [&](double v) {
    const bool low = spec.min_open ? !(v > spec.min) : !(v >= spec.min);
    const bool high = spec.max_open ? !(v < spec.max) : !(v <= spec.max);
    if (low || high) throw refuse("out of range");
  };
  switch (spec.type) {
    case ParameterType::real: {
      const UnitParse p = parse_quantity(text, spec.unit);
      if (!p.value) throw refuse(p.error);
      check_range(*p.value);
      return *p.value;
    }
    case ParameterType::integer: {
      const UnitParse p = parse_quantity(text, "1");
      if (!p.value) throw refuse(p.error);
      if (std::floor(*p.value) != *p.value) throw refuse("not an integer");
      // Beyond 9e15 a double no longer holds every integer (and 1e30 has no long long).
      if (std::fabs(*p.value) > 9.0e15) throw refuse("out of range");
      check_range(*p.value);
      return static_cast<long long>(*p.value);
    }
    case ParameterType::choice: {
      for (const auto& c : spec.choices)
        if (c == text) return c;
      throw refuse("not a known choice");
    }
    case ParameterType::boolean: {
      const std::string l = lower(text);
      if (l == "true" || l == "yes" || l == "on") return true;
      if (l == "false" || l == "no" || l == "off") return false;
      throw refuse("not a boolean");
    }
    case ParameterType::text:
      return text;
  }
  throw refuse("unsupported type");
}

ParameterSet parse_parameters(const std::vector<ParameterSpec>& specs, const YAML::Node& node,
                              const std::string& file, const std::string& path,
                              const std::vector<std::string>& reserved) {
  // A path that ends in a space is a flag ("--set "): its keys follow without a dot.
  auto child_path = [&](const std::string& key) {
    if (path.empty() || path.back() == ' ') return path + key;
    return path + "." + key;
  };
  if (node && !node.IsNull() && !node.IsMap())
    throw InputError(locate(file, node, path).describe() + " must be a map of parameters (key: value).");
  ParameterSet set;
  std::map<std::string, bool> known;
  for (const auto& s : specs) known[s.name] = true;
  if (node && node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        throw InputError(locate(file, kv.first, path).describe() +
                         " has a key that is not a plain name (a list or a map); allowed keys: " + [&] {
                           std::string list;
                           for (const auto& s : specs) list += (list.empty() ? "" : ", ") + s.name;
                           return list.empty() ? std::string("none") : list;
                         }() + ".");
      const std::string key = kv.first.Scalar();
      bool is_reserved = false;
      for (const auto& r : reserved) is_reserved = is_reserved || r == key;
      if (is_reserved) continue;
      if (!known.count(key)) {
        std::string list;
        for (const auto& s : specs) list += (list.empty() ? "" : ", ") + s.name;
        // And the keys the caller takes (a stage's integrator, a statistics module's
        // every), but not the one that chose the plugin (type, model): allowed too.
        for (const auto& r : reserved)
          if (r != "type" && r != "model") list += (list.empty() ? "" : ", ") + r;
        throw InputError(locate(file, kv.first, child_path(key)).describe() +
                         " is not a known key; allowed keys: " + (list.empty() ? "none" : list) + ".");
      }
      const ParameterSpec& spec = *std::find_if(specs.begin(), specs.end(),
                                                [&](const ParameterSpec& s) { return s.name == key; });
      const InputLocation where = locate(file, kv.second, child_path(key));
      if (!kv.second.IsScalar()) {
        // A list or map without a position came from a --set flow value: name the flag.
        const InputLocation at =
            kv.second.Mark().is_null() && !file.empty() ? InputLocation{"", 0, "--set " + child_path(key)} : where;
        throw InputError(at.describe() + " must be a single value; allowed: " + spec.allowed() + ".");
      }
      set.set(key, parse_parameter_value(spec, kv.second.Scalar(), where));
    }
  }
  for (const auto& spec : specs) {
    if (set.has(spec.name) || (spec.optional && !spec.default_text)) continue;
    if (!spec.default_text) {
      // At the map, where it was written (a base's section names the base's file).
      throw InputError(locate(file, node, child_path(spec.name)).describe() +
                       " is required and missing; allowed: " + spec.allowed() + ".");
    }
    set.set(spec.name, parse_parameter_value(spec, *spec.default_text,
                                             InputLocation{"", 0, child_path(spec.name) + " (default)"}));
  }
  return set;
}

ParameterSet parse_parameter_overrides(const std::vector<ParameterSpec>& specs,
                                       const std::vector<std::string>& assignments,
                                       const std::string& flag) {
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(flag + " '" + a + "' is refused; expected key=value.");
    node[a.substr(0, eq)] = a.substr(eq + 1);
  }
  return parse_parameters(specs, node, "", flag + " ");
}

const ParameterValue& ParameterSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' was not declared");
  return it->second;
}
double ParameterSet::real(const std::string& name) const { return std::get<double>(get(name)); }
long long ParameterSet::integer(const std::string& name) const { return std::get<long long>(get(name)); }
const std::string& ParameterSet::choice(const std::string& name) const {
  return std::get<std::string>(get(name));
}
bool ParameterSet::boolean(const std::string& name) const { return std::get<bool>(get(name)); }

std::string ParameterSet::to_text(const std::string& name) const {
  const auto& v = get(name);
  if (auto d = std::get_if<double>(&v)) return number_text(*d);
  if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto s = std::get_if<std::string>(&v)) return *s;
  return std::get<bool>(v) ? "true" : "false";
}

}  // namespace pendular
