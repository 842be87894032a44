#pragma once
// A run's resolved configuration (its config.resolved.yaml, written by the build that
// began the run) against this build's resolution of the same scene: where the two
// differ, and whether they differ only by keys this build resolves and that build did
// not have (each at its default here, since no scene could set a key its build did not
// know). A run begun by an older build is then still this scene's run: `--resume`
// continues it and a study counts its finished case as done, each saying which keys the
// rest of the run takes at their defaults.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace pendular {

// The first place where two resolved configurations differ, as "path: A there, B
// here" (the top level's output settings aside: they change no physics); empty where
// none is found. `at` is the path of the two nodes ("" for whole configurations).
std::string first_difference(const YAML::Node& there, const YAML::Node& here, const std::string& at = "");

// A key of this build's resolved configuration that the run's lacks, with its value here
// (a scalar's text, a section in YAML flow style).
struct AddedKey {
  std::string path;  // dotted, as --set names it ("neighbor.resort_disorder", "stages.0.x")
  std::string value;
};

// Whether the top level's `output` settings are compared: a run's checkpoint does not
// cover them (a resume may change them), a study's case does (they are its rows).
enum class OutputSettings { aside, compared };

// The keys `here` has and `there` lacks, where those are all that the two differ by and
// `scene` (the scene as given: its file, bases merged, --set applied) sets none of them,
// so that each is at this build's default; nullopt where the two differ otherwise (a
// value changed, a key gone) or the scene sets one of them (a choice the run's build
// never made). Empty where the two are the same.
std::optional<std::vector<AddedKey>> keys_added_by_this_build(const YAML::Node& there, const YAML::Node& here,
                                                              const YAML::Node& scene,
                                                              OutputSettings output = OutputSettings::aside);

// A deep copy of `resolved` without `keys` and without the top level's `output` (what a
// checkpoint's scene fingerprint covers, as the run's build resolved it).
YAML::Node without_keys(const YAML::Node& resolved, const std::vector<AddedKey>& keys);

// "neighbor.resort_disorder = 0.005, ..." for the log.
std::string describe_keys(const std::vector<AddedKey>& keys);

}  // namespace pendular
