#pragma once
// The plugin registry: every contact law, bridge model, integrator and statistics
// module registers under its YAML name, with its parameter table, by one line next
// to its definition:
//
//   PENDULAR_REGISTER_PLUGIN(pendular::BridgeModel, ToroidalBridge, "toroidal");
//
// The class provides `static std::string summary()`, `static
// std::vector<ParameterSpec> parameters()` and a constructor from `const
// ParameterSet&`. Plugins that no scene names are never constructed.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pendular/error.hpp"
#include "pendular/parameters.hpp"
#include "pendular/plugin.hpp"

namespace YAML {
class Node;
}

namespace pendular {

struct PluginInfo {
  std::string kind;     // "bridge", "contact", ...
  std::string name;     // YAML name
  std::string summary;  // one line
  std::vector<ParameterSpec> parameters;
  std::string origin = "built-in";  // or the path of the shared library
  bool built_in() const { return origin == "built-in"; }
  // "built-in" or "from /abs/lib.so", for the sentences that name a plugin.
  std::string origin_phrase() const { return built_in() ? origin : "from " + origin; }
};

class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Plugin>(const ParameterSet&)>;

  // The process-wide registry (built-in plugins and loaded libraries).
  static Registry& global();

  // The kinds users can choose from, in the order `pendular plugins` lists them.
  static const std::vector<std::string>& kinds();

  void add(PluginInfo info, Factory factory);
  bool contains(const std::string& kind, const std::string& name) const;
  // Throws InputError naming the kind, the name and what is available.
  const PluginInfo& info(const std::string& kind, const std::string& name) const;
  std::vector<PluginInfo> list(const std::string& kind = "") const;
  std::vector<std::string> names(const std::string& kind) const;

  template <class Interface>
  std::unique_ptr<Interface> create(const std::string& name, const ParameterSet& params) const {
    std::unique_ptr<Plugin> p = make(Interface::kind, name, params);
    return std::unique_ptr<Interface>(static_cast<Interface*>(p.release()));
  }

  // Creates the plugin a YAML map names under `key` (`model: toroidal`), with the
  // rest of the map as its parameters. `path` is the map's dotted YAML path.
  // `also_reserved`: keys of the map that belong to the caller, not to the plugin
  // (a stage's `integrator:`).
  template <class Interface>
  std::unique_ptr<Interface> create_from_yaml(const YAML::Node& node, const std::string& file,
                                              const std::string& path, const std::string& key,
                                              ParameterSet* resolved = nullptr,
                                              const std::vector<std::string>& also_reserved = {}) const {
    const std::string name = name_from_yaml(Interface::kind, node, file, path, key);
    std::vector<std::string> reserved{key};
    reserved.insert(reserved.end(), also_reserved.begin(), also_reserved.end());
    const PluginInfo& plugin = info(Interface::kind, name);
    ParameterSet params = parse_parameters(plugin.parameters, node, file, path, reserved);
    if (resolved) *resolved = params;
    try {
      return create<Interface>(name, params);
    } catch (const InputError& e) {
      // A plugin that refuses its parameters as a whole (tabulated's source, ...) does
      // not know where they were written: say it here.
      throw InputError(locate(file, node, path).describe() + ": " + e.what());
    } catch (const std::exception& e) {
      // Any other failure of a constructor (a library's own exception, a solver that
      // could not start): the slot, the model and where its code came from, not a bare
      // sentence; a failed build, not bad input (exit 1).
      throw RunError(failed_to_build(model_location(file, node, path, key), name, plugin,
                                     e.what()));
    } catch (...) {
      // Not a std::exception (`throw 42` in a plugin): without this, std::terminate.
      throw RunError(failed_to_build(model_location(file, node, path, key), name, plugin,
                                     "it threw an exception that is not a std::exception"));
    }
  }

  // Staging for libraries loaded at run time: registrations made while staging
  // (by the library's static initialisers) are held back until commit_staged().
  void begin_staging(const std::string& origin);
  std::vector<PluginInfo> staged() const;
  void commit_staged();
  void discard_staged();

 private:
  struct Entry {
    PluginInfo info;
    Factory factory;
  };
  std::unique_ptr<Plugin> make(const std::string& kind, const std::string& name,
                               const ParameterSet& params) const;
  // Where `key` (the model's name) stands in `node`.
  static InputLocation model_location(const std::string& file, const YAML::Node& node, const std::string& path,
                                      const std::string& key);
  // "contact.model = 'my-linear' (from lib.so) could not be built: why".
  static std::string failed_to_build(const InputLocation& where, const std::string& name, const PluginInfo& plugin,
                                     const std::string& why);
  // Refuses a library's parameter table with a name twice or a default out of its range.
  static void check_parameter_table(const PluginInfo& info);
  std::string name_from_yaml(const std::string& kind, const YAML::Node& node, const std::string& file,
                             const std::string& path, const std::string& key) const;
  std::map<std::string, std::map<std::string, Entry>> entries_;  // kind -> name -> entry
  bool staging_ = false;
  std::string staging_origin_;
  std::vector<Entry> staged_;
};

template <class Interface, class Impl>
struct Registrar {
  explicit Registrar(const char* name) {
    PluginInfo info{Interface::kind, name, Impl::summary(), Impl::parameters(), "built-in"};
    Registry::global().add(std::move(info), [](const ParameterSet& p) -> std::unique_ptr<Plugin> {
      return std::make_unique<Impl>(p);
    });
  }
};

}  // namespace pendular

#define PENDULAR_DETAIL_CAT2(a, b) a##b
#define PENDULAR_DETAIL_CAT(a, b) PENDULAR_DETAIL_CAT2(a, b)
#define PENDULAR_REGISTER_PLUGIN(Interface, Impl, yaml_name)                 \
  namespace {                                                                \
  const ::pendular::Registrar<Interface, Impl> PENDULAR_DETAIL_CAT(          \
      pendular_registrar_, __LINE__){yaml_name};                             \
  }
