// critical_stretch: a bond breaks for good once its stretch exceeds s0
// (theory.md §6; the paper's "s <= s0 breaks" is inverted, errata E3).  s0 comes
// from the material (eq. 26 / 27, per bond direction for crystals), or from
// damage.critical_stretch for every bond.  A bond between two grains has
// beta * s0 (eq. 29, beta = microstructure.grain_boundary_coefficient).
// Bonds touching a no-fail region never break.
#include <limits>

#include "pdsim/interfaces/damage.hpp"

namespace pdsim {
namespace {

class CriticalStretch final : public DamageModel {
 public:
  explicit CriticalStretch(const PluginArgs& args) {
    if (args.params.has("critical_stretch")) fixed_ = args.params.real("critical_stretch");
  }
  void bind(const Material& material, double gbc) override {
    material_ = &material;
    beta_ = gbc;
  }
  double critical_extension(const BondFailureQuery& q) const override {
    if (q.no_fail) return std::numeric_limits<double>::infinity();
    double s0 = fixed_ > 0.0 ? fixed_ : material_->critical_stretch(q.phi, q.grain_k, q.grain_j);
    if (q.grain_k != q.grain_j) s0 *= beta_;
    return s0 * q.length;
  }

 private:
  const Material* material_ = nullptr;
  double fixed_ = 0.0;
  double beta_ = 1.0;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Damage;
  d.name = "critical_stretch";
  d.description = "bonds break irreversibly beyond the critical stretch s0 (theory.md §6)";
  d.schema.real("critical_stretch")
      .with_unit("1")
      .positive()
      .with_doc("s0 for every bond (default: from the material's fracture toughness, per direction)");
  d.create = [](const PluginArgs& a) { return std::make_unique<CriticalStretch>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
