// single_crystal: the whole body is one grain of a given orientation
// (theory.md §9), the smallest microstructure plugin there is.  It is the
// out-of-tree example of docs/writing-a-plugin.md: built against the
// installed SDK (find_package(pdsim)), loaded with `pdsim --plugin-path`.
// scripts/test.sh checks that a scene run with it gives the same frame as the
// in-tree `layers` with one band of the same orientation.
#include "pdsim/interfaces/microstructure.hpp"

namespace {

class SingleCrystal final : public pdsim::Microstructure {
 public:
  explicit SingleCrystal(const pdsim::PluginArgs& args) : orientation_deg_(args.params.real("orientation_deg")) {}

  pdsim::GrainMap generate(const pdsim::MicrostructureInput& in) const override {
    pdsim::GrainMap map;
    map.grain.assign(in.points.size(), 0);
    map.orientation_deg = {orientation_deg_};
    map.seeds = {0.5 * (in.bounds.min + in.bounds.max)};
    return map;
  }

 private:
  double orientation_deg_;
};

void register_plugins(pdsim::Registrar& r) {
  pdsim::PluginDescriptor d;
  d.kind = pdsim::PluginKind::Microstructure;
  d.name = "single_crystal";
  d.description = "one grain over the whole body, of the given orientation (example out-of-tree plugin)";
  d.schema.real("orientation_deg").with_unit("deg").with_default(0.0).with_doc("crystal orientation of the body");
  d.create = [](const pdsim::PluginArgs& a) { return std::make_unique<SingleCrystal>(a); };
  r.add(std::move(d));
}

}  // namespace

PDSIM_PLUGIN(register_plugins)
