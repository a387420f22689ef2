// Test plugin library whose names clash: a second material "bb_isotropic"
// (a real plugin) and a second microstructure "test_one_grain" (from the
// test_good library).  Loading it next to either must fail and name both
// libraries.  The clash with bb_isotropic comes first, so with only
// test_good loaded the first descriptor is fine and the second clashes:
// nothing of this library may stay registered after the failure.
#include "pdsim/interfaces/material.hpp"
#include "pdsim/interfaces/microstructure.hpp"

namespace {

class Impostor final : public pdsim::PluginObject {};

pdsim::PluginDescriptor impostor(pdsim::PluginKind kind, const char* name) {
  pdsim::PluginDescriptor d;
  d.kind = kind;
  d.name = name;
  d.description = "test plugin: a duplicate name";
  d.create = [](const pdsim::PluginArgs&) { return std::make_unique<Impostor>(); };
  return d;
}

void register_plugins(pdsim::Registrar& r) {
  r.add(impostor(pdsim::PluginKind::Material, "bb_isotropic"));
  r.add(impostor(pdsim::PluginKind::Microstructure, "test_one_grain"));
}

}  // namespace

PDSIM_PLUGIN(register_plugins)
