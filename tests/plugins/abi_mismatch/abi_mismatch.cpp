// Test plugin library built with PDSIM_PLUGIN_ABI_OVERRIDE=999 (see
// CMakeLists.txt): its entry point reports ABI 999 and registers nothing
// for a host of another version.
#include <limits>

#include "pdsim/interfaces/damage.hpp"
#include "pdsim/plugin/plugin_abi.hpp"

namespace {

static_assert(pdsim::kPluginAbiVersion == 999, "this library must be built for the foreign ABI 999");

class Foreign final : public pdsim::DamageModel {
 public:
  void bind(const pdsim::Material&, double) override {}
  double critical_extension(const pdsim::BondFailureQuery&) const override {
    return std::numeric_limits<double>::infinity();
  }
};

void register_plugins(pdsim::Registrar& r) {
  pdsim::PluginDescriptor d;
  d.kind = pdsim::PluginKind::Damage;
  d.name = "test_foreign_abi";
  d.description = "test plugin built for plugin ABI 999";
  d.create = [](const pdsim::PluginArgs&) { return std::make_unique<Foreign>(); };
  r.add(std::move(d));
}

}  // namespace

PDSIM_PLUGIN(register_plugins)
