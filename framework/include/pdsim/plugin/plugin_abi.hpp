#pragma once
// The plugin ABI version of this build: a hash of the core's public headers
// and of the compiler and the flags that change what they compile to
// (pdsim/plugin/abi_hash.hpp, made at build time by cmake/PdsimAbiHash.cmake).
// A plugin built against other headers or flags carries another number, and
// the host refuses it, naming both (registry.cpp), instead of crashing.
// Only the host and cmake/PdsimPluginAbi.cpp include this header.
#include "pdsim/plugin/abi_hash.hpp"

namespace pdsim {

#ifdef PDSIM_PLUGIN_ABI_OVERRIDE  // only for the ABI-mismatch test plugin
inline constexpr int kPluginAbiVersion = PDSIM_PLUGIN_ABI_OVERRIDE;
#else
inline constexpr int kPluginAbiVersion = kGeneratedPluginAbi;
#endif

}  // namespace pdsim
