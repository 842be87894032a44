// `pendular plugins`: every registered plugin with its parameter table.
#include <nlohmann/json.hpp>

#include <iostream>

#include "commands.hpp"
#include "pendular/error.hpp"
#include "pendular/registry.hpp"
#include "pendular/runner.hpp"
#include "pendular/scene.hpp"
#include "pendular/statistics_set.hpp"

namespace pendular::app {
namespace {

// A plugin's parameters as a scene takes them: a statistics entry also takes `every`
// (the schedule's key, not the module's).
std::vector<ParameterSpec> parameters_of(const PluginInfo& info) {
  std::vector<ParameterSpec> params = info.parameters;
  if (info.kind == "statistics") params.push_back(statistics_every_parameter());
  return params;
}

}  // namespace

Command add_plugins_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "list every registered plugin and its parameters");
  auto kind = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--kind", *kind, "only this kind (scene, contact, bridge, integrator, statistics, stage)");
  cmd->add_flag("--json", *json, "print JSON");
  return [kind, json]() {
    const Registry& r = Registry::global();
    // The scene's own sections (material, time_step, ...) are tables too: listed as
    // the kind "scene", before the plugins.
    std::vector<SectionTable> sections = scene_section_tables();
    sections.push_back({"output", "what a run writes and how often", output_table()});
    if (!kind->empty()) {
      bool ok = *kind == "scene";
      std::string list = "scene";
      for (const auto& k : Registry::kinds()) {
        ok = ok || k == *kind;
        list += ", " + k;
      }
      if (!ok) throw InputError("--kind '" + *kind + "' is refused; allowed: " + list + ".");
    }
    const bool show_scene = kind->empty() || *kind == "scene";
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& t : show_scene ? sections : std::vector<SectionTable>{}) {
        nlohmann::json params = nlohmann::json::array();
        for (const auto& p : t.parameters)
          params.push_back({{"name", p.name}, {"unit", p.unit}, {"default", p.default_text ? *p.default_text : ""},
                            {"required", !p.default_text && !p.optional}, {"optional", p.optional},
                            {"allowed", p.allowed()}, {"help", p.help}});
        out.push_back({{"kind", "scene"}, {"name", t.section}, {"summary", t.summary}, {"origin", "built-in"},
                       {"parameters", params}});
      }
      for (const auto& info : r.list(*kind)) {
        nlohmann::json params = nlohmann::json::array();
        for (const auto& p : parameters_of(info))
          params.push_back({{"name", p.name}, {"unit", p.unit}, {"default", p.default_text ? *p.default_text : ""},
                            {"required", !p.default_text && !p.optional}, {"optional", p.optional}, {"allowed", p.allowed()}, {"help", p.help}});
        out.push_back({{"kind", info.kind}, {"name", info.name}, {"summary", info.summary},
                       {"origin", info.origin}, {"parameters", params}});
      }
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    if (show_scene) {
      std::cout << "scene (sections of a scene file that are not plugins):\n";
      for (const auto& t : sections) {
        std::cout << "  " << t.section << " - " << t.summary << "\n";
        for (const auto& p : t.parameters)
          std::cout << "      " << p.name << " (" << (p.unit == "1" ? "-" : p.unit) << ", " << p.default_description()
                    << "): " << p.help << "; allowed: " << p.allowed() << "\n";
      }
    }
    for (const auto& k : Registry::kinds()) {
      if (!kind->empty() && k != *kind) continue;
      std::cout << k << ":\n";
      const auto infos = r.list(k);
      if (infos.empty()) std::cout << "  (none registered)\n";
      for (const auto& info : infos) {
        std::cout << "  " << info.name << " - " << info.summary;
        if (info.origin != "built-in") std::cout << " [" << info.origin << "]";
        std::cout << "\n";
        for (const auto& p : parameters_of(info)) {
          std::cout << "      " << p.name << " (" << (p.unit == "1" ? "-" : p.unit) << ", "
                    << p.default_description() << "): "
                    << p.help << "; allowed: " << p.allowed() << "\n";
        }
      }
    }
    return 0;
  };
}

}  // namespace pendular::app
