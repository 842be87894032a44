#include "pendular/plugin_loader.hpp"

#include <dlfcn.h>

#include <filesystem>

#include "pendular/error.hpp"
#include "pendular/path_kind.hpp"
#include "pendular/plugin_api.hpp"
#include "pendular/registry.hpp"

namespace pendular {

namespace {
std::vector<std::string>& loaded_libraries() {
  static std::vector<std::string> loaded;
  return loaded;
}
}  // namespace

const std::vector<std::string>& loaded_plugin_libraries() { return loaded_libraries(); }

std::vector<std::string> load_plugin_library(const std::string& path, const std::string& where) {
  const std::string head = where + " '" + path + "'";
  if (path_kind(path, head, "the path of a plugin shared library (.so)") == PathKind::missing)
    throw InputError(head + " does not exist; give the path of a plugin shared library (.so).");
  // dlopen of a library already loaded runs no static initialiser again: loading the
  // same file twice (YAML and --plugin) is a no-op.
  std::vector<std::string>& loaded = loaded_libraries();
  const std::string canonical = std::filesystem::canonical(path).string();
  for (const auto& l : loaded)
    if (l == canonical) return {};
  Registry& registry = Registry::global();
  registry.begin_staging(path);
  // RTLD_NOW: unresolved symbols are reported here, not in the middle of a run.
  void* handle = dlopen(std::filesystem::absolute(path).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    registry.discard_staged();
    const char* err = dlerror();
    throw InputError(head + " cannot be loaded (" + std::string(err ? err : "unknown error") +
                     "); give a shared library built against the installed Pendular package.");
  }
  using VersionFn = int (*)();
  dlerror();
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, "pendular_plugin_abi_version"));
  if (!version) {
    registry.discard_staged();
    dlclose(handle);
    throw InputError(head + " does not export pendular_plugin_abi_version; it is not a Pendular plugin "
                     "(add PENDULAR_PLUGIN_LIBRARY() from <pendular/plugin_api.hpp> to it).");
  }
  const int v = version();
  if (v != PENDULAR_PLUGIN_ABI_VERSION) {
    registry.discard_staged();
    // The library's static objects were built for another layout: do not unload it
    // under them, keep it mapped and unused.
    throw InputError(head + " was built against plugin interface version " + std::to_string(v) +
                     " but this pendular provides version " + std::to_string(PENDULAR_PLUGIN_ABI_VERSION) +
                     "; rebuild the plugin against this installation.");
  }
  const auto staged = registry.staged();
  if (staged.empty()) {
    registry.discard_staged();
    throw InputError(head + " registers no plugin; add PENDULAR_REGISTER_PLUGIN(...) next to its classes.");
  }
  try {
    registry.commit_staged();
  } catch (const InputError& e) {
    throw InputError(head + ": " + e.what());
  }
  loaded.push_back(canonical);
  // The library stays loaded for the life of the process: the registry holds its factories.
  std::vector<std::string> names;
  for (const auto& info : staged) names.push_back(info.kind + "/" + info.name);
  return names;
}

}  // namespace pendular
