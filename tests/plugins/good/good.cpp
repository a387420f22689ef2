// Test plugin library that loads cleanly (tests/framework/registry_test.cpp).
// It registers a damage law that never breaks a bond and a one-grain
// microstructure whose scene check can fail on demand, and exports a count of its live objects, so a test can see
// that an object outlives its Registry and that its destructor runs.
#include <atomic>
#include <limits>
#include <stdexcept>

#include "pdsim/interfaces/damage.hpp"
#include "pdsim/interfaces/microstructure.hpp"

namespace {

std::atomic<int> live_objects{0};

class NeverBreaks final : public pdsim::DamageModel {
 public:
  void bind(const pdsim::Material&, double) override {}
  double critical_extension(const pdsim::BondFailureQuery&) const override {
    return std::numeric_limits<double>::infinity();
  }
};

class OneGrain final : public pdsim::Microstructure {
 public:
  explicit OneGrain(double orientation) : orientation_(orientation) { ++live_objects; }
  ~OneGrain() override { --live_objects; }
  pdsim::GrainMap generate(const pdsim::MicrostructureInput& in) const override {
    pdsim::GrainMap map;
    map.grain.assign(in.points.size(), 0);
    map.orientation_deg = {orientation_};
    return map;
  }

 private:
  double orientation_;
};

void register_plugins(pdsim::Registrar& r) {
  pdsim::PluginDescriptor damage;
  damage.kind = pdsim::PluginKind::Damage;
  damage.name = "test_never_breaks";
  damage.description = "test plugin: no bond ever breaks";
  damage.create = [](const pdsim::PluginArgs&) { return std::make_unique<NeverBreaks>(); };
  r.add(std::move(damage));

  pdsim::PluginDescriptor micro;
  micro.kind = pdsim::PluginKind::Microstructure;
  micro.name = "test_one_grain";
  micro.description = "test plugin: a single grain";
  micro.schema.real("orientation_deg").with_unit("deg").with_default(0.0).with_doc("orientation of the grain");
  // A cross-key check that fails in the two ways a plugin's check can:
  // with a located scene error (Params::fail) or with a plain exception.
  micro.check = [](const pdsim::PluginArgs& a, pdsim::Diagnostics&) {
    const double angle = a.params.real("orientation_deg");
    if (angle > 90.0) a.params.fail("orientation_deg", "must be at most 90 (test check)");
    if (angle < -90.0) throw std::runtime_error("the test check crashed");
  };
  micro.create = [](const pdsim::PluginArgs& a) {
    return std::make_unique<OneGrain>(a.params.real("orientation_deg"));
  };
  r.add(std::move(micro));
}

}  // namespace

// Not part of the plugin ABI: read by the tests through dlsym.
extern "C" __attribute__((visibility("default"))) int pdsim_test_live_objects() {
  return live_objects.load();
}

PDSIM_PLUGIN(register_plugins)
