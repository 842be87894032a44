#pragma once
#include <string>
#include <vector>

namespace pendular {

// Loads a plugin library: dlopen, check `pendular_plugin_abi_version` against the
// version this program was built with, then register what the library declared.
// Throws InputError (one sentence: the path, what is wrong, what to do) on a bad
// path, a missing symbol, another interface version, a library that registers
// nothing, or a name already taken. `where` names the input ("--plugin",
// "scene.yaml:3: plugins[0]"). Returns the names registered, as "kind/name".
std::vector<std::string> load_plugin_library(const std::string& path, const std::string& where);

// The libraries this process has loaded (--plugin and scenes' plugins:), as absolute
// canonical paths in load order: config.resolved.yaml lists them, so that the resolved
// file runs as it is and says where its models' code came from.
const std::vector<std::string>& loaded_plugin_libraries();

}  // namespace pendular
