// The out-of-tree example material examples/plugins/pmb_conical (issue 19):
// a micromodulus c0 (1 - r/delta) calibrated to the continuum.  Loaded as a
// plugin library like any user's, it must reproduce the continuum's bulk
// stiffness: its energy functional integrates to 1/2 eps:C:eps, and after
// the surface correction (which integrates this length-dependent bond
// energy, not a constant one) the interior energy density of a homogeneous
// strain does too.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene.hpp"
#include "physics/patch_helpers.hpp"

namespace pdsim::test {
namespace {

const Registry& registry_with_conical() {
  static const std::unique_ptr<Registry> r = [] {
    auto reg = std::make_unique<Registry>();
    reg->load_directory(PDSIM_PLUGIN_DIR);
    reg->load_library(std::filesystem::path(PDSIM_TEST_PLUGIN_DIR) / "libpdsim_pmb_conical.so");
    return reg;
  }();
  return *r;
}

std::string plate(const std::string& plane, double horizon_factor, const std::string& surface) {
  return "[scene]\nplane = \"" + plane +
         "\"\nthickness = 1.0e-3\n"
         "[lattice]\nspacing = 1.0e-3\nhorizon_factor = " +
         std::to_string(horizon_factor) +
         "\n"
         "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [0.05, 0.05]\n"
         "[material]\ntype = \"pmb_conical\"\nyoungs_modulus = 70e9\ndensity = 2700.0\n"
         "[corrections]\nsurface = \"" +
         surface +
         "\"\n"
         "[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n";
}

std::unique_ptr<Model> conical_model(const std::string& text) {
  const Scene scene = load_scene_text(text, "test.toml", {}, registry_with_conical());
  return Model::build(scene, registry_with_conical(), ModelNeeds{false});
}

// W = h/4 int_0^delta int_0^2pi c(r) r^2 s^2 dphi dr with s = n.eps.n, from
// the plugin's own bond constant: Simpson's rule in r (exact for the cubic
// c(r) r^2) and the trapezoidal rule in phi (exact for s^2).
double conical_energy(const Material& mat, const Strain& e, double h, double delta) {
  constexpr int kR = 200, kPhi = 720;
  const double ones[1] = {1.0};
  double sum = 0.0;
  for (int i = 0; i <= kR; ++i) {
    const double r = delta * i / kR;
    const double simpson = (i == 0 || i == kR) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    double angular = 0.0;
    for (int p = 0; p < kPhi; ++p) {
      const double phi = 2.0 * std::numbers::pi * p / kPhi, nx = std::cos(phi), ny = std::sin(phi);
      const double s = e.e11 * nx * nx + e.e22 * ny * ny + e.g12 * nx * ny;
      angular += mat.bond_constant(phi, r, 0, 0, ones) * s * s;
    }
    sum += simpson * r * r * angular * 2.0 * std::numbers::pi / kPhi;
  }
  return h / 4.0 * sum * delta / kR / 3.0;
}

TEST(PmbConical, ContinuumEnergyIsTheClassicalOne) {
  for (const std::string plane : {"stress", "strain"}) {
    auto m = conical_model(plate(plane, 3.0, "energy"));
    const Stiffness R = m->material->stiffness(0);
    // The continuum's own Poisson's ratio of a bond-based model.
    // nu = 1/3 in plane stress, 1/4 in plane strain: C12 / C11 = 1/3 in both.
    EXPECT_NEAR(R.R12 / R.R11, 1.0 / 3.0, 1e-12) << plane;
    for (const auto& e : patch_strains(1e-3)) {
      const double w = conical_energy(*m->material, e, m->context.thickness, m->context.horizon);
      EXPECT_NEAR(w / continuum_energy(R, e), 1.0, 1e-10) << plane;
    }
  }
}

// The micromodulus falls linearly and vanishes at the horizon.
TEST(PmbConical, MicromodulusIsConical) {
  auto m = conical_model(plate("stress", 3.0, "energy"));
  const double delta = m->context.horizon, ones[1] = {1.0};
  const double c0 = m->material->bond_constant(0.0, 0.0, 0, 0, ones);
  EXPECT_NEAR(c0, 36.0 * 70e9 / (std::numbers::pi * 1e-3 * std::pow(delta, 3)), 1e-9 * c0);
  EXPECT_NEAR(m->material->bond_constant(0.0, 0.25 * delta, 0, 0, ones), 0.75 * c0, 1e-12 * c0);
  EXPECT_EQ(m->material->bond_constant(0.0, delta, 0, 0, ones), 0.0);
}

// Bulk stiffness on the lattice: interior points of a uniformly strained
// plate carry the continuum's energy density.  The energy correction is
// built from the two uniaxial loadings, so those match to the O(strain)
// nonlinearity; the moment correction matches every strain.
TEST(PmbConical, InteriorEnergyMatchesContinuum) {
  for (const std::string surface : {"energy", "moment"}) {
    auto m = conical_model(plate("stress", 3.5, surface));
    const Stiffness R = m->material->stiffness(0);
    const auto interior = interior_points(*m, 2 * m->bonds.stencil.radius);
    ASSERT_FALSE(interior.empty());
    std::vector<double> W;
    const auto strains = patch_strains(1e-6);
    const std::size_t exact = surface == "moment" ? strains.size() : 2;
    for (std::size_t s = 0; s < exact; ++s) {
      apply_strain(*m, strains[s], {0.025, 0.025});
      m->energy_density(W);
      const double w0 = continuum_energy(R, strains[s]);
      for (auto c : interior) ASSERT_NEAR(W[c] / w0, 1.0, 1e-5) << surface << " strain case " << s;
    }
  }
}

// A linear field leaves interior points in equilibrium.
TEST(PmbConical, ForceVanishesForLinearFields) {
  auto m = conical_model(plate("stress", 3.0, "energy"));
  const auto interior = interior_points(*m, 3 * m->bonds.stencil.radius);
  ASSERT_GT(interior.size(), 100u);
  for (const auto& e : patch_strains(1e-4)) EXPECT_LT(interior_force_ratio(*m, interior, e, {0.025, 0.025}), 1e-10);
}

}  // namespace
}  // namespace pdsim::test
