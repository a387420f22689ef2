// bb_isotropic: the isotropic bond-based (PMB) model, theory.md §3.3.
//   c = 9 E / (pi h delta^3)       plane stress, nu fixed at 1/3
//   c = 48 E / (5 pi h delta^3)    plane strain, nu fixed at 1/4
//   s0 = sqrt(4 Gc / (c h delta^4))
// Any stated Poisson's ratio is accepted: the model represents the stated E
// with its own nu, and warns (pdsim compare shows the model error).
#include <cmath>
#include <numbers>

#include "pdsim/materials/bond_model.hpp"
#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/materials/isotropic_bond_based.hpp"
#include "pdsim/materials/material_keys.hpp"
#include "pdsim/materials/physical_material.hpp"

namespace pdsim {
namespace {

class BbIsotropic final : public BondBasedMaterial {
 public:
  explicit BbIsotropic(const PluginArgs& args) : scene_(args.scene) {
    const Params& p = args.params;
    E_ = isotropic_input(p).E;  // as given, or a cubic crystal's average
    rho_ = p.real("density");
    fracture_ = read_fracture(p);
    const double h = scene_.thickness, delta = scene_.horizon, pi = std::numbers::pi;
    c_ = scene_.plane == Plane::Stress ? 9.0 * E_ / (pi * h * delta * delta * delta)
                                       : 48.0 * E_ / (5.0 * pi * h * delta * delta * delta);
  }

  void set_grains(const std::vector<double>& orientation) override { grains_ = static_cast<int>(orientation.size()); }
  int grain_count() const override { return grains_; }
  double density() const override { return rho_; }
  std::vector<EnergyTerm> energy_terms() const override {
    return {{"bond", [](double, double) { return 1.0; }, true}};
  }
  Stiffness stiffness(int) const override {
    return rotate_cubic(isotropic_stiffness(E_, bond_based_poisson(scene_.plane), scene_.plane), 0.0);
  }
  double bond_constant(double, double, int, int, std::span<const double> G) const override { return c_ * G[0]; }
  double critical_stretch(double, int, int) const override {
    const double gc = fracture_.gc(E_, bond_based_poisson(scene_.plane), scene_.plane);
    const double h = scene_.thickness, d = scene_.horizon;
    return std::sqrt(4.0 * gc / (c_ * h * d * d * d * d));
  }

 private:
  SceneContext scene_;
  double E_ = 0, rho_ = 0, c_ = 0;
  int grains_ = 1;
  FractureParameters fracture_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Material;
  d.name = "bb_isotropic";
  d.description =
      "isotropic bond-based PD (PMB), Poisson's ratio fixed at 1/3 (stress) or 1/4 (strain); another stated nu warns "
      "(theory.md §3.3)";
  d.schema = isotropic_bond_based_schema();
  d.check = [](const PluginArgs& a, Diagnostics& diag) { check_isotropic_bond_based(a, "bb_isotropic", diag); };
  d.create = [](const PluginArgs& a) { return std::make_unique<BbIsotropic>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
