// `pendular sff RUN_DIR_OR_SNAPSHOT [--json]`: every built-in statistics module on one saved
// state: a run directory (its latest snapshot), a snapshot file, or an interactions
// CSV from any code (format: pendular/interaction_state.hpp, README).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <tuple>

#include "commands.hpp"
#include "flag_value.hpp"
#include "pendular/error.hpp"
#include "pendular/path_kind.hpp"
#include "pendular/interaction_state.hpp"
#include "pendular/registry.hpp"
#include "pendular/snapshot_writer.hpp"
#include "pendular/statistics_set.hpp"

namespace fs = std::filesystem;

namespace pendular::app {
namespace {

const std::string kSuffix = kInteractionsSuffix;  // (the snapshot writer's)

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The step number in a snapshot name (tag_0000001234_interactions.csv).
long snapshot_step(const std::string& name) {
  const std::string stem = name.substr(0, name.size() - kSuffix.size());
  const auto us = stem.rfind('_');
  try {
    return std::stol(stem.substr(us + 1));
  } catch (...) {
    return -1;
  }
}

std::string resolve_state_file(const std::string& arg) {
  const fs::path p(arg);
  const PathKind kind = path_kind(arg, "'" + arg + "'", "a run directory, a snapshot or an interactions CSV");
  if (kind == PathKind::missing)
    throw InputError("'" + arg + "' does not exist; expected a run directory, a snapshot or an interactions CSV.");
  if (kind == PathKind::folder) {
    const fs::path snaps = p / "snapshots";
    std::string best;
    long best_step = -2;
    if (fs::is_directory(snaps))
      for (const auto& e : fs::directory_iterator(snaps)) {
        const std::string name = e.path().filename().string();
        if (!ends_with(name, kSuffix)) continue;
        const long s = snapshot_step(name);
        // The latest step; of two at one step, the stage-end one (named after the stage).
        if (s > best_step || (s == best_step && name.rfind("step_", 0) != 0)) {
          best_step = s;
          best = e.path().string();
        }
      }
    if (best.empty())
      throw InputError("'" + arg + "' holds no snapshots/*" + kSuffix +
                       "; expected a run directory written by `pendular run`, a snapshot or an interactions CSV.");
    return best;
  }
  const std::string s = p.string();
  for (const std::string tail : {kParticlesSuffix, kNetworkSuffix, kStatisticsSuffix})
    if (ends_with(s, tail)) {
      const std::string csv = s.substr(0, s.size() - tail.size()) + kSuffix;
      if (!fs::exists(csv))
        throw InputError("snapshot '" + arg + "' has no saved interactions beside it (" + csv + " is missing).");
      return csv;
    }
  return s;
}

// The independence module's own parameter (bands, sectors): --bands accepts and
// refuses what `bands:` in a scene does, and its error names --bands.
const ParameterSpec& independence_spec(const std::string& name) {
  for (const auto& spec : Registry::global().info("statistics", "independence").parameters)
    if (spec.name == name) return spec;
  throw std::logic_error("the independence module has no parameter " + name);
}

std::string option_help(const std::string& what, const std::string& name) {
  const ParameterSpec& spec = independence_spec(name);
  return "independence: " + what + ", an integer in " + spec.range_text() + " (" + spec.default_description() + ")";
}

// A value as sff's text output writes it: 'undefined' where --json has null ('-' for
// one component of a tensor).
std::string text_value(double v, const char* format, const char* undefined = "undefined") {
  if (!std::isfinite(v)) return undefined;
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

Command add_sff_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sff", "recompute the stress decomposition, directional statistics and SFF of a saved state");
  struct Opts {
    std::string path;
    bool json = false;
    std::string bands, sectors;  // read by the independence module's table (flag_integer), not by CLI11
    bool capillary_force_anisotropy = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("RUN_DIR_OR_SNAPSHOT", o->path,
                  "a run directory (its latest snapshot), a snapshot (*_particles.vtu, *_interactions.csv) or an "
                  "interactions CSV with '# V = <m^3>' and the columns i, j, xi..zj, ri, rj, in_contact, fcx..fwz")
      ->required();
  cmd->add_flag("--json", o->json, "print every scalar and tensor as JSON, under the names of timeseries.csv");
  const CLI::Option* bands = cmd->add_option("--bands", o->bands, option_help("bands of the equal-area partition", "bands"));
  const CLI::Option* sectors = cmd->add_option("--sectors", o->sectors, option_help("azimuth sectors per band", "sectors"));
  cmd->add_flag("--capillary-force-anisotropy", o->capillary_force_anisotropy,
                "sff: keep G^wf in the capillary part (the paper assumes it zero)");
  return [o, bands, sectors]() {
    YAML::Node ind(YAML::NodeType::Map);
    ind["type"] = "independence";
    for (const auto& [option, name, text] : {std::tuple{bands, "bands", o->bands}, std::tuple{sectors, "sectors", o->sectors}})
      if (option->count() > 0) ind[name] = flag_integer(option->get_name(), text, independence_spec(name));
    const std::string file = resolve_state_file(o->path);
    InteractionState state = read_interactions_csv(file);
    state.source = file;
    YAML::Node list(YAML::NodeType::Sequence);
    for (const std::string name : {"stress-decomposition", "coordination", "fabric", "force-fabric"}) list.push_back(name);
    list.push_back(ind);
    YAML::Node sff(YAML::NodeType::Map);
    sff["type"] = "sff";
    sff["capillary_force_anisotropy"] = o->capillary_force_anisotropy ? "true" : "false";
    list.push_back(sff);
    const StatisticsSet set = make_statistics_set(list, "(pendular sff options)", nullptr);
    const auto results = set.compute(state);
    if (o->json) {
      std::cout << set.json(state, results) << "\n";
      return 0;
    }
    std::printf("state: %s\nV = %.6g m^3, N = %ld, %zu interaction records\n", file.c_str(), state.volume,
                state.particle_count, state.records.size());
    for (size_t k = 0; k < set.modules.size(); ++k) {
      std::printf("\n[%s]\n", set.names[k].c_str());
      const auto cols = set.modules[k]->columns();
      for (size_t c = 0; c < cols.size(); ++c)
        std::printf("  %-36s %s %s\n", cols[c].name.c_str(), text_value(results[k].scalars[c], "% .6g").c_str(),
                    cols[c].unit.c_str());
      for (const auto& t : results[k].tensors) {
        if (std::none_of(t.values.begin(), t.values.end(), [](double v) { return std::isfinite(v); })) {
          std::printf("  %-36s undefined\n", t.name.c_str());
          continue;
        }
        if (t.shape != std::vector<int>{3, 3}) {
          std::printf("  %-36s (%zu components: see --json)\n", t.name.c_str(), t.values.size());
          continue;
        }
        for (int a = 0; a < 3; ++a)
          std::printf("  %-36s [%s %s %s]\n", a == 0 ? t.name.c_str() : "", text_value(t.values[a * 3], "% .5g", "-").c_str(),
                      text_value(t.values[a * 3 + 1], "% .5g", "-").c_str(),
                      text_value(t.values[a * 3 + 2], "% .5g", "-").c_str());
      }
    }
    return 0;
  };
}

}  // namespace pendular::app
