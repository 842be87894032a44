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
  // All or nothing: check every name before adding any.
  for (const auto& e : pending) {
    if (contains(e.info.kind, e.info.name)) {
      throw InputError("plugin " + e.info.kind + " '" + e.info.name + "' from " + e.info.origin +
                       " is already registered (from " + entries_.at(e.info.kind).at(e.info.name).info.origin +
                       "); rename it in the library.");
    }
  }
  for (auto& e : pending) add(std::move(e.info), std::move(e.factory));
}

void Registry::discard_staged() {
  staging_ = false;
  staged_.clear();
}

}  // namespace pendular
