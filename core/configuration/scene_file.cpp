#include "pendular/scene_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <utility>

#include <spdlog/spdlog.h>

#include "pendular/error.hpp"
#include "pendular/node_origins.hpp"
#include "pendular/plugin_loader.hpp"
#include "pendular/registry.hpp"

namespace pendular {
namespace {

// The model a slot names: `bridge: none` or `bridge: {model: none, ...}`; "" otherwise.
std::string model_of(const YAML::Node& n) {
  if (!n) return "";
  if (n.IsScalar()) return n.Scalar();
  if (n.IsMap() && n["model"] && n["model"].IsScalar()) return n["model"].Scalar();
  return "";
}

std::vector<std::string> parameter_keys(const YAML::Node& n) {
  std::vector<std::string> keys;
  if (n && n.IsMap())
    for (const auto& kv : n)
      if (kv.first.as<std::string>() != "model") keys.push_back(kv.first.as<std::string>());
  return keys;
}

void log_model_reset(const std::string& origin, const std::string& slot, const std::string& from, const std::string& to,
                     const std::vector<std::string>& dropped) {
  std::string list;
  for (const auto& d : dropped) list += (list.empty() ? "" : ", ") + d;
  spdlog::info("{}: {} changes model from '{}' to '{}': its parameters restart from the defaults of '{}'{}", origin, slot,
               from, to, to, list.empty() ? std::string() : " (dropped: " + list + ")");
}

// A relative path written in a file in `from` as seen from `to` (absolute if `to` is empty).
std::string rebased(const std::string& p, const std::filesystem::path& from, const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute()) return p;
  const fs::path abs = fs::absolute(from / p).lexically_normal();
  if (to.empty()) return abs.string();
  const fs::path rel = abs.lexically_relative(fs::absolute(to).lexically_normal());
  return rel.empty() ? abs.string() : rel.string();
}

// The scene's own relative paths (particles.data_file, plugins[i]) rewritten. The
// rewritten value is a node of its own, remembered where the path was written (else it
// would read as a `--set` one in errors); `file` names the scene for nodes not
// remembered otherwise.
void rebase_paths(YAML::Node root, const std::filesystem::path& from, const std::filesystem::path& to,
                  const std::string& file, std::vector<RememberedNodes>& remembered) {
  auto rewrite = [&](YAML::Node written) {
    YAML::Node made(rebased(written.Scalar(), from, to));
    if (const std::optional<NodeOrigin> o = remembered_origin(written))
      remembered.push_back(remember_made_node(made, *o));
    else if (!written.Mark().is_null())
      remembered.push_back(remember_made_node(made, {file, written.Mark().line + 1}));
    return made;
  };
  // Looked up const: a non-const lookup of a missing key leaves a hidden empty entry.
  if (YAML::Node particles = std::as_const(root)["particles"]; particles && particles.IsMap()) {
    if (YAML::Node d = std::as_const(particles)["data_file"]; d && d.IsScalar()) particles["data_file"] = rewrite(d);
  }
  if (YAML::Node plugins = std::as_const(root)["plugins"]; plugins && plugins.IsSequence()) {
    for (size_t i = 0; i < plugins.size(); ++i)
      if (plugins[i].IsScalar()) plugins[i] = rewrite(plugins[i]);
  }
}

// A copy without positions: a value parsed from a `--set` flag has no line in the file,
// and errors about it name the flag (see locate() in parameters.cpp).
YAML::Node without_marks(const YAML::Node& n) {
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& e : n) out.push_back(without_marks(e));
    return out;
  }
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : n) out[kv.first.Scalar()] = without_marks(kv.second);
    return out;
  }
  return YAML::Node();
}

// Deep merge of `over` into `base` (both maps). `where` names `over`'s file for the log.
void merge_into(YAML::Node base, const YAML::Node& over, const std::string& where, const std::string& prefix) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node value = kv.second;
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.IsNull()) {
      // `capillary: ~` removes what the base set; so does a key left empty. Said, since
      // a required key removed so is reported missing later where the base set it.
      if (std::as_const(base)[key])
        spdlog::info("{}:{}: {} is null (~ or empty): the value its base gave is removed", where,
                     kv.first.Mark().line + 1, path);
      base.remove(key);
      continue;
    }
    // Looked up without writing: a non-const operator[] enters a hidden empty entry
    // for a missing key, which force_insert below would then sit beside.
    YAML::Node old = std::as_const(base)[key];
    if (old && old.IsMap() && value.IsMap()) {
      const std::string old_model = model_of(old), new_model = model_of(value);
      if (new_model.empty() || new_model == old_model) {
        merge_into(old, value, where, path);
        continue;
      }
    }
    if (old) {
      const std::string old_model = model_of(old), new_model = model_of(value);
      if (old.IsMap() && !old_model.empty() && !new_model.empty() && old_model != new_model)
        log_model_reset(where, path, old_model, new_model, parameter_keys(old));
      base[key] = value;
    } else {
      // The scene's own key node, with its position: a key made here would have none,
      // and errors about it would name `--set`. A hidden empty entry that an earlier
      // non-const lookup of the key left (yaml-cpp makes one) goes first, else lookups
      // would find it before this one.
      base.remove(key);
      base.force_insert(kv.first, value);
    }
  }
}

}  // namespace

// yaml-cpp keeps every entry of a map with a repeated key (and its operator[] returns
// one of them), and accepts keys that are lists or maps: refuse both where the file
// was written, so that no value of a scene is silently dropped.
std::string normalised_yaml(const std::string& text) {
  try {
    YAML::Emitter e;
    e << YAML::Load(text);
    return e.c_str();
  } catch (const YAML::Exception&) {
    return text;
  }
}

void refuse_repeated_keys(const YAML::Node& node, const std::string& file, const std::string& path) {
  auto line_of = [](const YAML::Node& n) { return std::to_string(n.Mark().line + 1); };
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) refuse_repeated_keys(node[i], file, path + "[" + std::to_string(i) + "]");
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
    refuse_repeated_keys(kv.second, file, child);
  }
}

YAML::Node load_yaml_document(std::istream& in, const std::string& path) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(in);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": the YAML is not well formed (" + e.msg + ").");
  }
  // A second document (after a `---`) would be dropped in silence (session 29's audit).
  if (documents.size() > 1)
    throw InputError(path + ":" + std::to_string(documents[1].Mark().line + 1) +
                     ": a second YAML document (after ---) is refused; allowed: one document per file.");
  return documents.empty() ? YAML::Node() : documents.front();
}

SceneFile SceneFile::load(const std::string& path) { return load(path, {}); }

SceneFile SceneFile::load(const std::string& path, const std::vector<std::string>& chain) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("scene file '" + path + "' is a directory; give the path of a YAML file.");
  std::ifstream in(path);
  if (!in) throw InputError("scene file '" + path + "' cannot be read; give the path of a YAML file.");
  SceneFile f;
  f.path_ = path;
  f.root_ = load_yaml_document(in, path);
  if (!f.root_.IsMap())
    throw InputError(path + ": the top level must be a map of sections (bridge:, capillary:, ...).");
  refuse_repeated_keys(f.root_, path, "");
  f.remembered_.push_back(remember_nodes_of_file(f.root_, path));
  f.compose(chain);
  return f;
}

void SceneFile::compose(std::vector<std::string> chain) {
  namespace fs = std::filesystem;
  const std::string self = fs::weakly_canonical(fs::absolute(path_)).string();
  chain.push_back(self);
  if (const YAML::Node b = root_["base"]) {
    const std::string where = path_ + ":" + std::to_string(b.Mark().line + 1) + ": base";
    if (!b.IsScalar() || b.Scalar().empty())
      throw InputError(where + " must be the path of another scene file (relative to this one).");
    const fs::path dir = fs::path(path_).parent_path();
    fs::path base_path(b.Scalar());
    if (base_path.is_relative()) base_path = dir / base_path;
    const std::string canonical = fs::weakly_canonical(fs::absolute(base_path)).string();
    for (const auto& c : chain)
      if (c == canonical) {
        std::string cycle;
        for (const auto& x : chain) cycle += fs::path(x).filename().string() + " -> ";
        throw InputError(where + " = " + b.Scalar() + " makes a cycle (" + cycle + fs::path(canonical).filename().string() +
                         "); allowed: a chain of bases that ends in a file without base:.");
      }
    if (!fs::exists(base_path))
      throw InputError(where + " = " + b.Scalar() + ": " + base_path.string() +
                       " does not exist; allowed: the path of a scene file, relative to " + path_ + ".");
    SceneFile base = load(base_path.string(), chain);
    remembered_.insert(remembered_.end(), base.remembered_.begin(), base.remembered_.end());
    rebase_paths(base.root_, base_path.parent_path(), dir, base.path_, remembered_);
    const YAML::Node own_set = root_["set"];
    root_.remove("set");
    root_.remove("base");
    merge_into(base.root_, root_, path_, "");
    root_ = base.root_;
    if (own_set) root_["set"] = own_set;
  }
  if (const YAML::Node s = root_["set"]) {
    const std::string where = path_ + ":" + std::to_string(s.Mark().line + 1) + ": set";
    if (!s.IsMap()) throw InputError(where + " must be a map of path.to.key: value (applied as --set).");
    root_.remove("set");
    for (const auto& kv : s)
      set_value(kv.first.as<std::string>(), kv.second,
                path_ + ":" + std::to_string(kv.first.Mark().line + 1) + ": set." + kv.first.as<std::string>());
  }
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

void SceneFile::set(const std::string& assignment) { set(std::vector<std::string>{assignment}); }

void SceneFile::set(const std::vector<std::string>& assignments) {
  std::vector<Assignment> parsed;
  for (const auto& a : assignments) parsed.push_back(parse_assignment(a));
  set_values(parsed);
}

void SceneFile::set_values(const std::vector<Assignment>& assignments) {
  auto chooses_model = [&](const Assignment& a) {
    if (a.path.size() > 6 && a.path.compare(a.path.size() - 6, 6, ".model") == 0) return true;
    if (a.value.IsMap() && a.value["model"]) return true;
    // `bridge=none`: a scalar for a key that holds a model slot.
    const YAML::Node& root = root_;  // (a const look: no key made)
    return a.path.find('.') == std::string::npos && a.value.IsScalar() && !model_of(root[a.path]).empty();
  };
  for (const bool models : {true, false})
    for (const auto& a : assignments)
      if (chooses_model(a) == models) set_value(a.path, a.value, a.origin);
}

SceneFile::Assignment SceneFile::parse_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "' is refused; expected path.to.key=value.");
  // The path as errors print it is accepted too (stages[1].stress for stages.1.stress),
  // and spaces around it are not part of a key (`--set 'stages.1.stress = 5 kPa'`
  // refused an invisible "stress "; session 29's audit).
  std::string path;
  for (const char ch : assignment.substr(0, eq)) {
    if (ch == '[') path += '.';
    else if (ch != ']') path += ch;
  }
  const auto p0 = path.find_first_not_of(" \t"), p1 = path.find_last_not_of(" \t");
  path = p0 == std::string::npos ? std::string() : path.substr(p0, p1 - p0 + 1);
  const std::string text = assignment.substr(eq + 1);
  if (path.empty()) throw InputError("--set '" + assignment + "' is refused; expected path.to.key=value.");
  const std::string origin = "--set '" + assignment + "'";
  YAML::Node value;
  const auto first = text.find_first_not_of(" \t");
  if (first != std::string::npos && (text[first] == '{' || text[first] == '[')) {
    // A whole section or list as a YAML flow value: bridge={model: toroidal, solver: paper}.
    try {
      const YAML::Node parsed = YAML::Load(text);
      refuse_repeated_keys(parsed, origin, "");
      value = without_marks(parsed);
    } catch (const YAML::ParserException& e) {
      throw InputError(origin + " is refused: the value is not a well-formed YAML flow value (" + e.msg +
                       "); allowed: a scalar, {key: value, ...} or [a, b, ...].");
    }
  } else {
    value = YAML::Node(text);
  }
  return {path, value, origin};
}

void SceneFile::set_value(const std::string& path, const YAML::Node& given, const std::string& origin) {
  // A copy: assigning a yaml-cpp handle shares the node, and later overrides below it
  // would write through into the caller's value.
  // (YAML::Clone would give a --set value a position, line 1 of no file: copy it
  // without one, so that errors name the flag.)
  const YAML::Node value = given.Mark().is_null() ? without_marks(given) : YAML::Clone(given);
  // A copy of a value a scene file wrote (its `set:` section) names that file.
  if (!given.Mark().is_null())
    if (const std::optional<NodeOrigin> o = remembered_origin(given))
      remembered_.push_back(remember_copy(value, *o));
  std::vector<std::string> keys;
  size_t start = 0;
  for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1) keys.push_back(path.substr(start, dot - start));
  keys.push_back(path.substr(start));
  for (const auto& k : keys)
    if (k.empty()) throw InputError(origin + " is refused; expected path.to.key=value.");
  // yaml-cpp nodes are handles: walk down, creating maps where a key is missing. A
  // key that is a number indexes a list (stages.2.max_axial_strain=0.1).
  auto is_index = [](const std::string& k) { return k.find_first_not_of("0123456789") == std::string::npos; };
  std::vector<YAML::Node> chain{root_};
  const auto& kinds = Registry::kinds();  // the model slots: bridge, contact, integrator, ...
  for (size_t i = 0; i < keys.size(); ++i) {
    YAML::Node here = chain.back();
    const bool last = i + 1 == keys.size();
    if (here.IsSequence()) {
      if (!is_index(keys[i]) || keys[i].size() > 9 || std::stoul(keys[i]) >= here.size())
        throw InputError(origin + " is refused: " + (i ? keys[i - 1] : std::string("the scene")) +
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
    const bool model_slot = i == 0 && std::find(kinds.begin(), kinds.end(), keys[0]) != kinds.end();
    if (next && next.IsScalar() && (keys[i + 1] == "model" || model_slot)) {
      // `bridge: none` given as a name: bridge.model=... (or a parameter of the slot,
      // bridge.solver=... after bridge=toroidal) turns it into a slot map.
      const std::string name = next.Scalar();
      here[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = here[keys[i]];
      next["model"] = name;
    }
    if (next && !next.IsMap() && !next.IsSequence())
      throw InputError(origin + " is refused: " + keys[i] + " is not a map in " + path_ + ".");
    if (!next) {
      here[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = here[keys[i]];
    }
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  const std::string& key = keys.back();
  if (key == "model" && keys.size() > 1 && value.IsScalar()) {
    // A model slot given another model: its parameters belong to the old model, so the
    // section restarts from the new model's defaults.
    const std::string slot = path.substr(0, path.size() - 6);
    const YAML::Node old = parent["model"];
    if (old && old.IsScalar() && old.Scalar() != value.Scalar()) {
      std::vector<std::string> dropped;
      for (const auto& kv : parent)
        if (kv.first.as<std::string>() != "model") dropped.push_back(kv.first.as<std::string>());
      for (const auto& d : dropped) parent.remove(d);
      log_model_reset(origin, slot, old.Scalar(), value.Scalar(), dropped);
    }
    parent["model"] = value;
    return;
  }
  const YAML::Node old = parent[key];
  const std::string old_model = model_of(old), new_model = model_of(value);
  if (old && old.IsMap() && !old_model.empty() && !new_model.empty() && old_model != new_model)
    log_model_reset(origin, path, old_model, new_model, parameter_keys(old));
  parent[key] = value;
}

void SceneFile::make_paths_absolute() {
  rebase_paths(root_, std::filesystem::path(path_).parent_path(), "", path_, remembered_);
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
