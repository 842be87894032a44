#pragma once
// A study file (DESIGN.md, "Studies"): one base scene, the axes along which its cases
// differ, seeds, a reference case and the metrics to compare. Parsed and expanded into
// cases here; running them is study_runner's, comparing them study_collation's.
//
//   base: ../configs/quickstart.yaml        relative to the study file
//   set: {particles.generate.count: 1000}   applied to every case, as --set
//   vary:                                   one block, or a list of blocks (cases concatenated)
//     grid: {path: [values...], ...}        every combination
//     zip:  {path: [values...], ...}        lists walked together (x the grid when both)
//     one_at_a_time: {path: [values...]}    each value of each path alone (not with grid/zip)
//     seeds: [1, 2]                         optional, this block's seeds (else the study's)
//   seeds: [1, 2, 3]                        particles.generate.seed
//   reference: {path: value, ..., seed: 1}  the case errors are measured against
//   metrics: [peak_q, "q@0.05", "omega_w@peak", "D_s_aniso@critical"]
//
// Every case takes the reference's value for a path its block does not vary, so a
// list of one-axis blocks (or one_at_a_time) moves one knob at a time from the
// reference; identical cases are kept once (the first name wins).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pendular/scene_file.hpp"

namespace pendular {

struct StudyCase {
  std::string name;       // stable, readable, file-system safe: the folder and file names
  std::string full_name;  // the name from the values; `name` is it shortened where too long
  // One value per study axis (Study::axes order); a null node: the base's value.
  std::vector<YAML::Node> values;
  // Where each value was given ("study.yaml:5: material.friction"; "" for a null value).
  std::vector<std::string> origins;
  std::optional<long> seed;
  std::string seed_origin;  // "study.yaml:3: seeds"
};

// The longest case name (bytes) used as a file name: a path component holds 255 bytes
// and the study adds suffixes to it (`.yaml.tmp.<pid>`: 17 bytes), so 200 leaves room.
constexpr size_t kMaxCaseNameBytes = 200;

// `full` itself when it fits kMaxCaseNameBytes; else its first axes (cut after a whole
// `path=value`, where one fits) + "+...+" + 16 hex digits of a 64-bit FNV-1a hash of
// `full`: readable, the same in every run (a resumed study finds its folders), and two
// different long names never share one in practice.
std::string shortened_case_name(const std::string& full);

struct StudyMetric {
  std::string text;    // as written: "q@0.05"
  std::string column;  // "q" (a summary.json key when `at` is None)
  enum class At { Summary, Strain, Peak, Critical } at = At::Summary;
  double strain = 0.0;  // for At::Strain
};

struct Study {
  std::string path;       // the study file
  std::string base_path;  // the base scene, as found from the study file
  std::vector<std::pair<std::string, YAML::Node>> set;  // path -> value, in order
  std::vector<std::string> set_origins;
  std::vector<std::string> axes;  // every varied path, in order of first appearance
  std::vector<StudyCase> cases;
  std::vector<StudyMetric> metrics;
  int reference = -1;  // index into cases; -1: no reference
  bool seeds = false;  // some case has a seed (the seed column)
};

// Throws InputError (exit 2) with the file, line, YAML path, value and what is allowed.
Study load_study(const std::string& path);

// A metric's text parsed: `name`, `name@0.05`, `name@peak`, `name@critical`.
StudyMetric parse_metric(const std::string& text, const std::string& where);

// The case's scene: the base with the study's set, the case's axis values and seed
// applied, relative paths made absolute (so it can be written anywhere).
SceneFile compose_case(const Study& study, const StudyCase& c);

// The composed scene as YAML text, with a comment naming the study and the case.
std::string case_yaml(const Study& study, const StudyCase& c);

// A value as it appears in names and in study.csv: scalars as written, sections as
// flow YAML ({model: toroidal}).
std::string value_text(const YAML::Node& v);

// An error of `pendular run` on the case's composed config (`config_path`:LINE: PATH
// ...) said where the user gave the value: the study file's line of the `set:` entry,
// axis value or seeds that wrote PATH (or a section above or below it). Any other
// error is returned as it is.
std::string attribute_case_error(const Study& study, const StudyCase& c, const std::string& config_path,
                                 const std::string& error);

}  // namespace pendular
