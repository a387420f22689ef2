// osb_isotropic: the isotropic ordinary state-based model (Madenci & Oterkus
// form, the paper's section 2), theory.md §3.1.
//   d = 2 / (pi h delta^3),  a = (kappa - 2 G) / 2,  b = 6 G / (pi h delta^4)
//   plane stress kappa = E / (2 (1 - nu)), plane strain E / (2 (1 + nu)(1 - 2 nu))
//   s0 = sqrt(Gc / (b h delta^5 + 8/9 a d^2 h^2 delta^7))   (theory.md §6)
#include <cmath>
#include <numbers>

#include "pdsim/materials/bond_model.hpp"
#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/materials/material_keys.hpp"
#include "pdsim/materials/physical_material.hpp"

namespace pdsim {
namespace {

class OsbIsotropic final : public StateBasedMaterial {
 public:
  explicit OsbIsotropic(const PluginArgs& args) : scene_(args.scene) {
    const Params& p = args.params;
    const IsotropicInput in = isotropic_input(p);  // E, nu as given, or a cubic crystal's average
    E_ = in.E;
    nu_ = *in.nu;
    rho_ = p.real("density");
    fracture_ = read_fracture(p);
    const double h = scene_.thickness, delta = scene_.horizon, pi = std::numbers::pi;
    const double kappa =
        scene_.plane == Plane::Stress ? E_ / (2.0 * (1.0 - nu_)) : E_ / (2.0 * (1.0 + nu_) * (1.0 - 2.0 * nu_));
    const double G = E_ / (2.0 * (1.0 + nu_));
    b_ = 6.0 * G / (pi * h * std::pow(delta, 4));
    set_state_constants(0.5 * (kappa - 2.0 * G), 2.0 / (pi * h * std::pow(delta, 3)), delta);
  }

  void set_grains(const std::vector<double>& orientation) override { grains_ = static_cast<int>(orientation.size()); }
  int grain_count() const override { return grains_; }
  double density() const override { return rho_; }
  std::vector<EnergyTerm> energy_terms() const override {
    return {{"bond", [](double, double) { return 1.0; }, true}};
  }
  Stiffness stiffness(int) const override { return rotate_cubic(isotropic_stiffness(E_, nu_, scene_.plane), 0.0); }
  double bond_constant(double, double, int, int, std::span<const double> G) const override { return b_ * G[0]; }
  double critical_stretch(double, int, int) const override {
    const double gc = fracture_.gc(E_, nu_, scene_.plane);
    const double h = scene_.thickness, delta = scene_.horizon;
    const double denom = b_ * h * std::pow(delta, 5) + 8.0 / 9.0 * a() * d() * d() * h * h * std::pow(delta, 7);
    return std::sqrt(gc / denom);
  }
  double b() const { return b_; }

 private:
  SceneContext scene_;
  double E_ = 0, nu_ = 0, rho_ = 0, b_ = 0;
  int grains_ = 1;
  FractureParameters fracture_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Material;
  d.name = "osb_isotropic";
  d.description = "isotropic ordinary state-based PD, any Poisson's ratio (theory.md §3.1)";
  add_isotropic_material_keys(d.schema);
  add_density_key(d.schema);
  add_fracture_keys(d.schema);
  d.check = [](const PluginArgs& a, Diagnostics& diag) {
    check_isotropic_material(a.params, true, diag);
    check_fracture_keys(a.params, a.scene, diag);
  };
  d.create = [](const PluginArgs& a) { return std::make_unique<OsbIsotropic>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
