#pragma once
// What a plugin library built outside the tree includes. Put PENDULAR_PLUGIN_LIBRARY()
// once in the library and PENDULAR_REGISTER_PLUGIN(...) next to each plugin; the
// library is then loaded with `plugins: [path/to/libx.so]` or `--plugin PATH`.
#include "pendular/registry.hpp"

// Bumped whenever a plugin interface (BridgeModel, ContactLaw, ...), the registry or
// the parameter types change in a way that breaks binary compatibility.
// 2 (session 22): Stage gained ends_with_next_step() among its virtual functions and
// StageOutcome its figures and warning; a stage plugin built against 1 would call the
// wrong functions.
// 3 (session 25): Stage gained ramp_strain() among its virtual functions.
#define PENDULAR_PLUGIN_ABI_VERSION 3

#define PENDULAR_PLUGIN_LIBRARY()                                                   \
  extern "C" __attribute__((visibility("default"))) int pendular_plugin_abi_version() { \
    return PENDULAR_PLUGIN_ABI_VERSION;                                             \
  }
