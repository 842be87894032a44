#include "pendular/scene_file.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "pendular/error.hpp"
#include "pendular/plugin_loader.hpp"

namespace pendular {

namespace {

// yaml-cpp keeps every entry of a map with a repeated key (and its operator[] returns
// one of them), and accepts keys that are lists or maps: refuse both where the file
// was written, so that no value of a scene is silently dropped.
void check_keys(const YAML::Node& node, const std::string& file, const std::string& path) {
  auto line_of = [](const YAML::Node& n) { return std::to_string(n.Mark().line + 1); };
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) check_keys(node[i], file, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      throw InputError(file + ":" + line_of(kv.first) + ": " + (path.empty() ? "the top level" : path) +
                       " has a key that is a list or a map; allowed: a plain name as key.");
    const std::string key = kv.first.Scalar();
    const std::string child = path.empty() ? key : path + "." + key;
    const auto [it, fresh] = seen.emplace(key, kv.first);
    if (!fresh)
      throw InputError(file + ":" + line_of(kv.first) + ": " + child + " is given twice (also on line " +
                       line_of(it->second) + "); allowed: each key once per map.");
    check_keys(kv.second, file, child);
  }
}

}  // namespace

SceneFile SceneFile::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("scene file '" + path + "' is a directory; give the path of a YAML file.");
  std::ifstream in(path);
  if (!in) throw InputError("scene file '" + path + "' cannot be read; give the path of a YAML file.");
  SceneFile f;
  f.path_ = path;
  try {
    f.root_ = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": the YAML is not well formed (" + e.msg + ").");
  }
  if (!f.root_.IsMap())
    throw InputError(path + ": the top level must be a map of sections (bridge:, capillary:, ...).");
  check_keys(f.root_, path, "");
  return f;
}

void SceneFile::require_known_keys(const std::vector<std::string>& allowed) const {
  for (const auto& kv : root_) {
    const std::string key = kv.first.Scalar();  // load() refused keys that are not scalars
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (ok) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(locate(path_, kv.first, key).describe() + " is not a known section; allowed: " + list + ".");
  }
}

void SceneFile::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "' is refused; expected path.to.key=value.");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  size_t start = 0;
  for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1) keys.push_back(path.substr(start, dot - start));
  keys.push_back(path.substr(start));
  for (const auto& k : keys)
    if (k.empty()) throw InputError("--set '" + assignment + "' is refused; expected path.to.key=value.");
  // yaml-cpp nodes are handles: walk down, creating maps where a key is missing. A
  // key that is a number indexes a list (stages.2.max_axial_strain=0.1).
  auto is_index = [](const std::string& k) { return k.find_first_not_of("0123456789") == std::string::npos; };
  std::vector<YAML::Node> chain{root_};
  for (size_t i = 0; i < keys.size(); ++i) {
    YAML::Node here = chain.back();
    const bool last = i + 1 == keys.size();
    if (here.IsSequence()) {
      if (!is_index(keys[i]) || keys[i].size() > 9 || std::stoul(keys[i]) >= here.size())
        throw InputError("--set '" + assignment + "' is refused: " + (i ? keys[i - 1] : std::string("the scene")) +
                         " is a list of " + std::to_string(here.size()) + " in " + path_ + "; allowed: an index 0.." +
                         std::to_string(here.size() ? here.size() - 1 : 0) + " in place of '" + keys[i] + "'.");
      const size_t k = std::stoul(keys[i]);
      if (last) {
        here[k] = YAML::Node(value);  // a fresh node: errors name --set, not a line of the file
        return;
      }
      chain.push_back(here[k]);
      continue;
    }
    if (last) break;
    YAML::Node next = here[keys[i]];
    if (next && !next.IsMap() && !next.IsSequence())
      throw InputError("--set '" + assignment + "' is refused: " + keys[i] + " is not a map in " + path_ + ".");
    if (!next) {
      here[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = here[keys[i]];
    }
    chain.push_back(next);
  }
  chain.back()[keys.back()] = YAML::Node(value);  // a fresh node: errors name --set, not a line of the file
}

std::vector<std::string> SceneFile::load_plugins() const {
  std::vector<std::string> names;
  const YAML::Node list = root_["plugins"];
  if (!list) return names;
  const std::string where = path_ + ":" + std::to_string(list.Mark().line + 1) + ": plugins";
  if (!list.IsSequence()) throw InputError(where + " must be a list of shared library paths.");
  const auto base = std::filesystem::path(path_).parent_path();
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string item_where =
        path_ + ":" + std::to_string(list[i].Mark().line + 1) + ": plugins[" + std::to_string(i) + "]";
    if (!list[i].IsScalar()) throw InputError(item_where + " must be a path to a shared library.");
    std::filesystem::path p(list[i].Scalar());
    if (p.is_relative()) p = base / p;
    for (auto& n : load_plugin_library(p.string(), item_where)) names.push_back(n);
  }
  return names;
}

std::vector<ParameterSpec> capillary_parameters() {
  return {
      // Finite, physical ranges: suction up to 1 GPa (far beyond the cavitation of
      // water), surface tension up to 1 N/m (mercury: 0.49 N/m).
      ParameterSpec::real("suction", "Pa").above(0).at_most(1e9).described("matric suction S = u_a - u_w, constant"),
      ParameterSpec::real("surface_tension", "N/m")
          .defaults_to(0.073)
          .above(0)
          .at_most(1)
          .described("water-air surface tension T (paper Table 1: 0.073 N/m)"),
      ParameterSpec::real("contact_angle", "deg")
          .defaults_to(0.0)
          .at_least(0)
          .below(90)
          .described("solid-water-air contact angle theta (paper: 0, ideally hydrophilic)"),
  };
}

CapillaryConditions capillary_conditions(const ParameterSet& p) {
  return {p.real("suction"), p.real("surface_tension"), p.real("contact_angle") * std::numbers::pi / 180.0};
}

}  // namespace pendular
