// pmb_conical: an isotropic bond-based (PMB) material whose micromodulus
// falls linearly with the bond length, written as an out-of-tree plugin
// against the public headers only (docs/writing-a-material.md).
//
//   c(r) = c0 (1 - r / delta)
//
// Calibration (docs/theory.md §3.3, "A length-dependent micromodulus"): the
// energy density of a homogeneous strain eps, with s = n.eps.n,
//   W = 1/4 int_H c(r) s^2 r dV = h/4 int_0^delta c(r) r^2 dr int_0^2pi s^2 dphi,
// and int_0^delta (1 - r/delta) r^2 dr = delta^3 / 12 (a constant c gives
// delta^3 / 3).  Matching W to 1/2 eps:C:eps of the isotropic continuum
// fixes Poisson's ratio as for every PMB (1/3 in plane stress, 1/4 in plane
// strain) and
//   c0 = 36 E / (pi h delta^3)         plane stress
//   c0 = 192 E / (5 pi h delta^3)      plane strain
// four times the constant micromodulus.  The fracture energy of the bonds
// crossing a line, G0 = h s0^2 int_0^delta c(r) r^3 dr = h s0^2 c0 delta^4 / 20,
// gives the critical stretch
//   s0 = sqrt(20 Gc / (c0 h delta^4)).
//
// The length dependence lives in bond_constant and in the energy term's
// weight (so that the surface correction integrates this bond energy, not a
// constant one); the kernels of BondBasedMaterial run unchanged.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "pdsim/materials/bond_model.hpp"
#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/materials/isotropic_bond_based.hpp"
#include "pdsim/materials/material_keys.hpp"
#include "pdsim/materials/physical_material.hpp"

namespace pmb_conical {

using namespace pdsim;

// c0 of the calibration above, in N/m^6.
double conical_c0(double E, Plane plane, double h, double delta) {
  const double d3 = delta * delta * delta, pi = std::numbers::pi;
  return plane == Plane::Stress ? 36.0 * E / (pi * h * d3) : 192.0 * E / (5.0 * pi * h * d3);
}

class PmbConical final : public BondBasedMaterial {
 public:
  explicit PmbConical(const PluginArgs& args) : scene_(args.scene) {
    const Params& p = args.params;
    E_ = isotropic_input(p).E;
    rho_ = p.real("density");
    fracture_ = read_fracture(p);
    c0_ = conical_c0(E_, scene_.plane, scene_.thickness, scene_.horizon);
  }

  void set_grains(const std::vector<double>& orientation) override { grains_ = static_cast<int>(orientation.size()); }
  int grain_count() const override { return grains_; }
  double density() const override { return rho_; }
  // One energy term, weighted by the micromodulus profile.
  std::vector<EnergyTerm> energy_terms() const override {
    const double delta = scene_.horizon;
    EnergyTerm t{"bond", [delta](double, double r) { return profile(r, delta); }, true};
    t.length_dependent = true;
    return {t};
  }
  Stiffness stiffness(int) const override {
    return rotate_cubic(isotropic_stiffness(E_, bond_based_poisson(scene_.plane), scene_.plane), 0.0);
  }
  double bond_constant(double, double length, int, int, std::span<const double> G) const override {
    return c0_ * profile(length, scene_.horizon) * G[0];
  }
  double critical_stretch(double, int, int) const override {
    const double gc = fracture_.gc(E_, bond_based_poisson(scene_.plane), scene_.plane);
    const double h = scene_.thickness, d = scene_.horizon;
    return std::sqrt(20.0 * gc / (c0_ * h * d * d * d * d));
  }

 private:
  // 1 - r / delta; bonds of the lattice family reach a little beyond delta
  // (partial-volume bonds), where the profile is kept at 0 rather than negative.
  static double profile(double r, double delta) { return std::max(0.0, 1.0 - r / delta); }

  SceneContext scene_;
  double E_ = 0, rho_ = 0, c0_ = 0;
  int grains_ = 1;
  FractureParameters fracture_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Material;
  d.name = "pmb_conical";
  d.description =
      "isotropic bond-based PD with a conical micromodulus c0 (1 - r/delta), calibrated to the "
      "continuum energy (docs/theory.md §3.3)";
  d.schema = isotropic_bond_based_schema();  // E (or a crystal's average), density, fracture keys
  d.check = [](const PluginArgs& a, Diagnostics& diag) { check_isotropic_bond_based(a, "pmb_conical", diag); };
  d.create = [](const PluginArgs& a) { return std::make_unique<PmbConical>(a); };
  r.add(std::move(d));
}

}  // namespace pmb_conical

PDSIM_PLUGIN(pmb_conical::register_plugins)
