// Volume corrections (theory.md §4, paper eq. 23 with errata E5).
//   partial_volume: the family reaches delta + dx/2 and
//     nu = 1                          for |xi| <= delta - dx/2
//     nu = (delta + dx/2 - |xi|) / dx for delta - dx/2 < |xi| <= delta + dx/2
//   none: the family is |xi| <= delta, every neighbour at full volume.
#include "pdsim/interfaces/corrections.hpp"

namespace pdsim {
namespace {

class PartialVolume final : public VolumeCorrection {
 public:
  double family_radius(double dx, double horizon) const override { return horizon + 0.5 * dx; }
  double factor(double len, double dx, double horizon) const override {
    if (len <= horizon - 0.5 * dx) return 1.0;
    if (len <= horizon + 0.5 * dx) return (horizon + 0.5 * dx - len) / dx;
    return 0.0;
  }
};

class NoVolumeCorrection final : public VolumeCorrection {
 public:
  double family_radius(double, double horizon) const override { return horizon; }
  double factor(double len, double, double horizon) const override {
    return len <= horizon * (1.0 + 1e-12) ? 1.0 : 0.0;
  }
};

void register_plugins(Registrar& r) {
  PluginDescriptor pv;
  pv.kind = PluginKind::VolumeCorrection;
  pv.name = "partial_volume";
  pv.description = "neighbours cut by the horizon count with the share of their cell inside it (theory.md §4)";
  pv.create = [](const PluginArgs&) { return std::make_unique<PartialVolume>(); };
  r.add(std::move(pv));
  PluginDescriptor none;
  none.kind = PluginKind::VolumeCorrection;
  none.name = "none";
  none.description = "no volume correction: neighbours within the horizon count in full";
  none.create = [](const PluginArgs&) { return std::make_unique<NoVolumeCorrection>(); };
  r.add(std::move(none));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
