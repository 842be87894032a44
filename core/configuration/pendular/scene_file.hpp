#pragma once
// A scene's YAML file: parsed once, with errors that name the file and line, a check
// of its top-level keys, and the `plugins: [lib.so, ...]` list that loads plugin
// libraries before anything is created from the registry.
//
// Composition: `base: other.yaml` (relative to the file; chains allowed, cycles
// refused) starts the scene from another file, deep-merged: maps merge key by key, a
// list or a scalar replaces, a null (`capillary: ~`) removes the key, and a model slot
// (a section with `model:`, or a model name as a scalar) given another model replaces
// the whole section, so the new model starts from its defaults. Relative paths of the
// base (particles.data_file, plugins) stay relative to the base's folder. After the
// merge, `set: {path.to.key: value, ...}` applies overrides exactly as `--set` does
// (e.g. into a list: `stages.0.friction: 0.9`). `base` and `set` are gone from root().
#include <yaml-cpp/yaml.h>

#include <istream>
#include <string>
#include <vector>

#include "pendular/bridge_model.hpp"
#include "pendular/node_origins.hpp"
#include "pendular/parameters.hpp"

namespace pendular {

// The one YAML document of a scene or study file: a syntax error names the file, line
// and column; a second document (after `---`) is refused, not dropped.
YAML::Node load_yaml_document(std::istream& in, const std::string& path);

class SceneFile {
 public:
  // Throws InputError: file missing or unreadable, YAML syntax error (with line and
  // column), or a top level that is not a map.
  static SceneFile load(const std::string& path);

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }
  bool has(const std::string& key) const { return static_cast<bool>(root_[key]); }
  YAML::Node section(const std::string& key) const { return root_[key]; }

  // Refuses a top-level key that is not in `allowed`: one sentence with the file,
  // the line, the key and the allowed keys.
  void require_known_keys(const std::vector<std::string>& allowed) const;

  // Applies a command-line override `path.to.key=value` (`--set`): creates the maps on
  // the way if needed. A value starting with { or [ is a YAML flow value (a whole
  // section: `bridge={model: toroidal, solver: paper}`). Setting a model slot to
  // another model (`bridge.model=none`, `bridge=none`, `bridge={model: ...}`) replaces
  // the slot's parameters by the new model's defaults and says so in the log. Throws
  // InputError for a malformed assignment, naming the flag and its text.
  void set(const std::string& assignment);

  // The same for a value already parsed: `origin` names it in errors and in the log
  // (e.g. "--set 'bridge=none'" or "study.yaml:4: set.bridge").
  void set_value(const std::string& path, const YAML::Node& value, const std::string& origin);

  // Overrides given together (a run's --set flags; a study case's set: and axis
  // values): those that choose a model (`bridge.model=...`, `bridge=none`,
  // `bridge={model: ...}`) first, in their order, then the others in theirs. So a
  // parameter given beside a model is the new model's whichever comes first, not
  // dropped by the model's reset when it comes after (session 29's audit, item 2); one
  // the new model does not have is refused as an unknown key.
  struct Assignment {
    std::string path;
    YAML::Node value;
    std::string origin;
  };
  void set_values(const std::vector<Assignment>& assignments);
  void set(const std::vector<std::string>& assignments);

  // Rewrites the relative paths the scene holds (particles.data_file, plugins) as
  // absolute ones, so that root() can be written to a file in another folder.
  void make_paths_absolute();

  // Loads every library listed under `plugins:` (paths relative to the file's
  // folder unless absolute). Returns the registered "kind/name" entries.
  std::vector<std::string> load_plugins() const;

 private:
  // One `path.to.key=value` of --set, parsed (a value starting with { or [ as YAML).
  static Assignment parse_assignment(const std::string& assignment);
  static SceneFile load(const std::string& path, const std::vector<std::string>& chain);
  // Composition (see above): merges the `base:` chain under root_ and applies `set:`.
  void compose(std::vector<std::string> chain);

  std::string path_;
  YAML::Node root_;
  // The files of root_'s nodes (this file's, its bases', their rewritten paths), for
  // locate(): kept while any copy of the scene lives.
  std::vector<RememberedNodes> remembered_;
};

// yaml-cpp keeps every entry of a map with a repeated key and accepts keys that are
// lists or maps: refuses both (InputError naming `file`, the line and the YAML path),
// for scene and study files alike.
void refuse_repeated_keys(const YAML::Node& node, const std::string& file, const std::string& path);

// A YAML document's text as yaml-cpp emits it: the same text for the same document,
// whichever program wrote it (for comparing resolved configs); a text that does not
// parse is returned as it is.
std::string normalised_yaml(const std::string& text);

// The constant-suction conditions as a parameter table (`capillary:` in a scene):
// suction [Pa] (required), surface_tension [N/m] (default 0.073, the paper's water),
// contact_angle [deg] (default 0, in [0, 90)).
std::vector<ParameterSpec> capillary_parameters();
CapillaryConditions capillary_conditions(const ParameterSet& p);

}  // namespace pendular
