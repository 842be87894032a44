#include "pendular/registry.hpp"

#include <yaml-cpp/yaml.h>

namespace pendular {

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

const std::vector<std::string>& Registry::kinds() {
  static const std::vector<std::string> k = {"contact", "bridge", "integrator", "statistics", "stage"};
  return k;
}

void Registry::add(PluginInfo info, Factory factory) {
  if (staging_) {
    info.origin = staging_origin_;
    staged_.push_back({std::move(info), std::move(factory)});
    return;
  }
  auto& table = entries_[info.kind];
  if (table.count(info.name)) {
    throw InputError("plugin " + info.kind + " '" + info.name + "' from " + info.origin +
                     " is already registered (from " + table.at(info.name).info.origin +
                     "); choose another name.");
  }
  const std::string name = info.name;
  table.emplace(name, Entry{std::move(info), std::move(factory)});
}

bool Registry::contains(const std::string& kind, const std::string& name) const {
  auto it = entries_.find(kind);
  return it != entries_.end() && it->second.count(name);
}

std::vector<std::string> Registry::names(const std::string& kind) const {
  std::vector<std::string> out;
  auto it = entries_.find(kind);
  if (it != entries_.end())
    for (const auto& [n, e] : it->second) out.push_back(n);
  return out;
}

const PluginInfo& Registry::info(const std::string& kind, const std::string& name) const {
  auto it = entries_.find(kind);
  if (it != entries_.end()) {
    auto jt = it->second.find(name);
    if (jt != it->second.end()) return jt->second.info;
  }
  std::string list;
  for (const auto& n : names(kind)) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown " + kind + " plugin '" + name + "'; available: " + (list.empty() ? "none" : list) +
                   " (load others with plugins: [lib.so] or --plugin).");
}

std::vector<PluginInfo> Registry::list(const std::string& kind) const {
  std::vector<PluginInfo> out;
  for (const auto& k : kinds()) {
    if (!kind.empty() && k != kind) continue;
    auto it = entries_.find(k);
    if (it == entries_.end()) continue;
    for (const auto& [n, e] : it->second) out.push_back(e.info);
  }
  return out;
}

std::unique_ptr<Plugin> Registry::make(const std::string& kind, const std::string& name,
                                       const ParameterSet& params) const {
  info(kind, name);  // throws a clear error for an unknown name
  return entries_.at(kind).at(name).factory(params);
}

InputLocation Registry::model_location(const std::string& file, const YAML::Node& node, const std::string& path,
                                       const std::string& key) {
  const std::string at = path.empty() ? key : path + "." + key;
  return node.IsMap() && node[key] ? locate(file, node[key], at) : locate(file, node, at);
}

std::string Registry::failed_to_build(const InputLocation& where, const std::string& name, const PluginInfo& plugin,
                                      const std::string& why) {
  return where.describe() + " = '" + name + "' (" + plugin.origin_phrase() +
         ") could not be built: " + why;
}

std::string Registry::name_from_yaml(const std::string& kind, const YAML::Node& node, const std::string& file,
                                     const std::string& path, const std::string& key) const {
  const InputLocation where = locate(file, node, path.empty() ? key : path + "." + key);
  if (!node.IsMap() || !node[key] || !node[key].IsScalar()) {
    std::string list;
    for (const auto& n : names(kind)) list += (list.empty() ? "" : ", ") + n;
    throw InputError(where.describe() + " is required and missing; allowed: one of " + list + ".");
  }
  const std::string name = node[key].Scalar();
  if (!contains(kind, name)) {
    std::string list;
    for (const auto& n : names(kind)) list += (list.empty() ? "" : ", ") + n;
    throw InputError(locate(file, node[key], where.path).describe() + " = '" + name +
                     "' is not a known " + kind + " plugin; allowed: one of " + list + ".");
  }
  return name;
}

void Registry::begin_staging(const std::string& origin) {
  staging_ = true;
  staging_origin_ = origin;
  staged_.clear();
}

std::vector<PluginInfo> Registry::staged() const {
  std::vector<PluginInfo> out;
  for (const auto& e : staged_) out.push_back(e.info);
  return out;
}

void Registry::commit_staged() {
  staging_ = false;
  std::vector<Entry> pending = std::move(staged_);
  staged_.clear();
  // All or nothing: check every name and parameter table before adding any.
  for (const auto& e : pending) {
    if (contains(e.info.kind, e.info.name)) {
      throw InputError("plugin " + e.info.kind + " '" + e.info.name + "' from " + e.info.origin +
                       " is already registered (from " + entries_.at(e.info.kind).at(e.info.name).info.origin +
                       "); rename it in the library.");
    }
    check_parameter_table(e.info);
  }
  for (auto& e : pending) add(std::move(e.info), std::move(e.factory));
}

void Registry::check_parameter_table(const PluginInfo& info) {
  // A library's table is checked as it loads, not when a scene uses it: a name given
  // twice showed twice in `pendular plugins` and took one of the two values; a default
  // outside the parameter's own range was blamed on the user ("statistics[0].x
  // (default) = '5' is refused") at every run that did not set it.
  const std::string who = "plugin " + info.kind + " '" + info.name + "' from " + info.origin;
  for (size_t k = 0; k < info.parameters.size(); ++k) {
    const ParameterSpec& spec = info.parameters[k];
    for (size_t m = 0; m < k; ++m)
      if (info.parameters[m].name == spec.name)
        throw InputError(who + " declares the parameter '" + spec.name +
                         "' twice; allowed: each name once in its parameters().");
    if (!spec.default_text) continue;
    try {
      parse_parameter_value(spec, *spec.default_text, InputLocation{"", 0, spec.name + " (default)"});
    } catch (const InputError& e) {
      throw InputError(who + " declares a default its own table refuses (" + e.what() +
                       "); allowed: a default within the parameter's range, or no default.");
    }
  }
}

void Registry::discard_staged() {
  staging_ = false;
  staged_.clear();
}

}  // namespace pendular
