// Test plugin library: damage law "test_throws" registers fine, but its
// factory throws, as a plugin that rejects its input late would.  The host
// must turn that into a PluginError naming the plugin and this library.
#include <stdexcept>

#include "pdsim/interfaces/damage.hpp"

namespace {

void register_plugins(pdsim::Registrar& r) {
  pdsim::PluginDescriptor d;
  d.kind = pdsim::PluginKind::Damage;
  d.name = "test_throws";
  d.description = "test plugin: its factory throws";
  d.create = [](const pdsim::PluginArgs&) -> std::unique_ptr<pdsim::PluginObject> {
    throw std::runtime_error("deliberate failure in set-up");
  };
  r.add(std::move(d));
}

}  // namespace

PDSIM_PLUGIN(register_plugins)
