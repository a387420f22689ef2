#pragma once
// The plugin ABI.  Every material, damage law, correction scheme, integrator,
// microstructure generator and reference solver is a shared library that
// exports exactly one entry point (made by PDSIM_PLUGIN below).  The host
// calls it with its ABI version and a Registrar; the plugin registers its
// descriptors only if the versions agree, and always returns its own
// version, so the host can refuse a mismatch and name both numbers.
#include <functional>
#include <memory>
#include <string>

#include <boost/dll/alias.hpp>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/params/params.hpp"
#include "pdsim/params/schema.hpp"
#include "pdsim/plugin/scene_context.hpp"

namespace pdsim {

// The plugin ABI version this library was built for: a hash of the core's
// public headers and of the compiler and flags (pdsim/plugin/plugin_abi.hpp).
// Defined by a source that pdsim_add_plugin adds to every plugin
// (cmake/PdsimPluginAbi.cpp), so that only that source, not every file that
// includes this header, is recompiled when the hash changes.
int built_plugin_abi();

inline constexpr const char* kPluginEntrySymbol = "pdsim_plugin_entry";

enum class PluginKind {
  Material,
  Damage,
  SurfaceCorrection,
  VolumeCorrection,
  Integrator,
  Microstructure,
  Reference,
};
const char* kind_name(PluginKind kind);  // "material", "surface_correction", ...
bool kind_from_name(const std::string& name, PluginKind& kind);
const std::vector<PluginKind>& all_plugin_kinds();

// Base of every object a plugin creates.  Its virtual destructor lives in the
// framework library, so dynamic_cast to the kind's interface works across
// library boundaries.
class PluginObject {
 public:
  virtual ~PluginObject();
};

// What a factory receives: its own validated section and the scene-wide facts.
struct PluginArgs {
  const Params& params;
  const SceneContext& scene;
};

struct PluginDescriptor {
  PluginKind kind = PluginKind::Material;
  std::string name;
  std::string description;  // one line, for `pdsim plugins`
  Schema schema;            // the keys of its scene section (besides the selector)
  // Optional cross-key checks that a schema cannot express; they run in
  // `pdsim check` as well as `pdsim run`, and add to the collected errors.
  std::function<void(const PluginArgs&, Diagnostics&)> check;
  std::function<std::unique_ptr<PluginObject>(const PluginArgs&)> create;
};

class Registrar {
 public:
  virtual ~Registrar();
  virtual void add(PluginDescriptor descriptor) = 0;
};

// Signature of the single exported entry point.
using PluginEntryFn = int(int host_abi_version, Registrar* registrar);

}  // namespace pdsim

// PDSIM_PLUGIN(fn): export the entry point of this library; fn(Registrar&)
// adds the library's descriptors.  Use it once per plugin library.
#define PDSIM_PLUGIN(register_function)                                              \
  namespace {                                                                        \
  int pdsim_plugin_entry_impl(int host_abi_version, ::pdsim::Registrar* registrar) { \
    if (host_abi_version == ::pdsim::built_plugin_abi() && registrar != nullptr) {   \
      register_function(*registrar);                                                 \
    }                                                                                \
    return ::pdsim::built_plugin_abi();                                              \
  }                                                                                  \
  }                                                                                  \
  BOOST_DLL_ALIAS(pdsim_plugin_entry_impl, pdsim_plugin_entry)
