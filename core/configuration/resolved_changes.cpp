#include "pendular/resolved_changes.hpp"

#include <cstdlib>

namespace pendular {
namespace {

// A node as the messages show it: a scalar's text, a section in flow style.
std::string text_of(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(absent)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::vector<std::string> map_keys(const YAML::Node& n) {
  std::vector<std::string> keys;
  for (const auto& kv : n) keys.push_back(kv.first.as<std::string>());
  return keys;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  size_t b = 0;
  while (true) {
    const size_t e = path.find('.', b);
    parts.push_back(path.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return parts;
}

// The node `parts[0 .. depth)` names under `root`: through maps by key and through
// lists by index; an undefined node where there is none (a section given as a scalar, a
// model slot's `bridge: toroidal`, has no keys under it). Looked up through const nodes
// and moved along with reset: a Node's assignment would write into the tree.
YAML::Node node_at(const YAML::Node& root, const std::vector<std::string>& parts, size_t depth) {
  YAML::Node n;
  n.reset(root);
  for (size_t p = 0; p < depth; ++p) {
    const std::string& part = parts[p];
    const YAML::Node& cn = n;
    if (cn.IsMap()) {
      const YAML::Node next = cn[part];
      if (!next) return YAML::Node(YAML::NodeType::Undefined);
      n.reset(next);
    } else if (cn.IsSequence()) {
      char* end = nullptr;
      const unsigned long i = std::strtoul(part.c_str(), &end, 10);
      if (part.empty() || *end != '\0' || i >= cn.size()) return YAML::Node(YAML::NodeType::Undefined);
      n.reset(cn[i]);
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
  }
  return n;
}

// Whether `path` names a node of `scene`.
bool sets(const YAML::Node& scene, const std::string& path) {
  const std::vector<std::string> parts = split_path(path);
  return node_at(scene, parts, parts.size()).IsDefined();
}

// keys_added_by_this_build's walk: false where the two differ by more than added keys.
bool collect_added(const YAML::Node& there, const YAML::Node& here, const std::string& at, const YAML::Node& scene,
                   bool output_aside, std::vector<AddedKey>& added) {
  const std::string prefix = at.empty() ? "" : at + ".";
  if (there.IsMap() && here.IsMap()) {
    for (const std::string& k : map_keys(there)) {
      if (output_aside && at.empty() && k == "output") continue;
      if (!here[k]) return false;  // a key gone: another build's table, not only added keys
      if (!collect_added(there[k], here[k], prefix + k, scene, output_aside, added)) return false;
    }
    for (const std::string& k : map_keys(here)) {
      if ((output_aside && at.empty() && k == "output") || there[k]) continue;
      if (sets(scene, prefix + k)) return false;
      added.push_back({prefix + k, text_of(here[k])});
    }
    return true;
  }
  if (there.IsSequence() && here.IsSequence()) {
    if (there.size() != here.size()) return false;
    for (size_t i = 0; i < there.size(); ++i)
      if (!collect_added(there[i], here[i], prefix + std::to_string(i), scene, output_aside, added)) return false;
    return true;
  }
  return text_of(there) == text_of(here);
}

}  // namespace

std::string first_difference(const YAML::Node& there, const YAML::Node& here, const std::string& at) {
  const std::string here_path = at.empty() ? "" : at + ".";
  // (A key one side lacks is an invalid node there, whose type may not be asked.)
  const bool both = there.IsDefined() && here.IsDefined();
  if (both && there.IsMap() && here.IsMap()) {
    // Each key once: there's, then those only here has.
    std::vector<std::string> keys = map_keys(there);
    for (const std::string& k : map_keys(here))
      if (!there[k]) keys.push_back(k);
    for (const auto& k : keys) {
      if (at.empty() && k == "output") continue;
      const std::string d = first_difference(there[k], here[k], here_path + k);
      if (!d.empty()) return d;
    }
    return "";
  }
  if (both && there.IsSequence() && here.IsSequence() && there.size() == here.size()) {
    for (size_t i = 0; i < there.size(); ++i) {
      const std::string d = first_difference(there[i], here[i], here_path + std::to_string(i));
      if (!d.empty()) return d;
    }
    return "";
  }
  if (text_of(there) == text_of(here)) return "";
  return at + ": " + text_of(there) + " there, " + text_of(here) + " here";
}

std::optional<std::vector<AddedKey>> keys_added_by_this_build(const YAML::Node& there, const YAML::Node& here,
                                                              const YAML::Node& scene, OutputSettings output) {
  std::vector<AddedKey> added;
  if (!there.IsMap() || !here.IsMap() ||
      !collect_added(there, here, "", scene, output == OutputSettings::aside, added))
    return std::nullopt;
  return added;
}

YAML::Node without_keys(const YAML::Node& resolved, const std::vector<AddedKey>& keys) {
  YAML::Node copy = YAML::Clone(resolved);
  if (copy.IsMap()) copy.remove("output");
  for (const AddedKey& k : keys) {
    const std::vector<std::string> parts = split_path(k.path);
    YAML::Node parent = node_at(copy, parts, parts.size() - 1);
    if (parent.IsDefined() && parent.IsMap()) parent.remove(parts.back());
  }
  return copy;
}

std::string describe_keys(const std::vector<AddedKey>& keys) {
  std::string s;
  for (const AddedKey& k : keys) s += (s.empty() ? "" : ", ") + k.path + " = " + k.value;
  return s;
}

}  // namespace pendular
