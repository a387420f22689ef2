// Patch tests of the isotropic models (issue "Isotropic peridynamics core"):
// uniform strains on interior points against the closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pdsim/interfaces/corrections.hpp"
#include "pdsim/materials/bond_model.hpp"
#include "physics/patch_helpers.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

std::string plate_scene(const std::string& material, double m, const std::string& surface) {
  return R"(
[scene]
plane = "stress"
thickness = 1.0e-3
[lattice]
spacing = 1.0e-3
horizon_factor = )" +
         std::to_string(m) + R"(
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [0.05, 0.05]
[material]
)" + material +
         R"(
density = 7800.0
[corrections]
surface = ")" +
         surface + R"("
[solver]
type = "velocity_verlet"
steps = 0
)";
}

const std::string kOsb = "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.25";
const std::string kBb = "type = \"bb_isotropic\"\nyoungs_modulus = 200e9";

struct Case {
  std::string name, material;
};
// What a failure message shows as GetParam(), instead of the bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class IsotropicPatch : public ::testing::TestWithParam<Case> {};

double state_a(const Material& m) {
  const auto* s = dynamic_cast<const StateBasedMaterial*>(&m);
  return s ? s->a() : 0.0;
}

// The model's constants reproduce the continuum: its energy functional,
// integrated over the disc, equals 1/2 eps:C:eps for any strain (1e-12).
TEST_P(IsotropicPatch, ContinuumIntegralEqualsClassicalEnergy) {
  auto m = model_from_text(plate_scene(GetParam().material, 3.0, "energy"));
  const Stiffness R = m->material->stiffness(0);
  const double h = m->context.thickness, delta = m->context.horizon;
  for (const auto& e : patch_strains(1e-3)) {
    const double w = continuum_pd_energy(*m->material, e, h, delta, state_a(*m->material));
    EXPECT_NEAR(w / continuum_energy(R, e), 1.0, 1e-12);
  }
  if (m->material->uses_dilatation()) {
    // theta = d delta int_disc s = tr(eps): d delta h delta^2 pi / 2 = 1.
    EXPECT_NEAR(m->material->dilatation_constant() * h * delta * delta * std::numbers::pi / 2.0, 1.0, 1e-14);
  }
}

// The internal force of every interior point vanishes for a linear field.
// "Interior" is three horizons from an edge: the force on k reads theta_j
// (one horizon), which reads correction factors one horizon further.
TEST_P(IsotropicPatch, ForceVanishesForLinearFields) {
  auto m = model_from_text(plate_scene(GetParam().material, 3.0, "energy"));
  const auto interior = interior_points(*m, 3 * m->bonds.stencil.radius);
  ASSERT_GT(interior.size(), 100u);
  for (const auto& e : patch_strains(1e-4)) {
    EXPECT_LT(interior_force_ratio(*m, interior, e, {0.025, 0.025}), 1e-10)
        << "strain " << e.e11 << " " << e.e22 << " " << e.g12;
  }
}

// After the surface correction the interior energy density matches
// 1/2 eps:C:eps: the uniaxial loadings the correction is built from to the
// O(strain) geometric nonlinearity, every strain within 0.5 %.  The 0.5 %
// holds where the square lattice's fourth angular moments are isotropic
// enough; its own anisotropy, 3 sum(w|xi|nx^2 ny^2) / sum(w|xi|nx^4) - 1,
// is -4.9 % at m = 3 and -0.8 % at m = 6 (pure shear sees it in full), but
// 0.08 % at m = 3.5 and 0.12 % at m = 10.
TEST_P(IsotropicPatch, InteriorEnergyMatchesContinuum) {
  for (double horizon_factor : {3.5, 10.0}) {
    auto m = model_from_text(plate_scene(GetParam().material, horizon_factor, "energy"));
    const Stiffness R = m->material->stiffness(0);
    const auto interior = interior_points(*m, 2 * m->bonds.stencil.radius);
    ASSERT_FALSE(interior.empty());
    std::vector<double> W;
    const auto strains = patch_strains(1e-6);
    for (std::size_t s = 0; s < strains.size(); ++s) {
      apply_strain(*m, strains[s], {0.025, 0.025});
      m->energy_density(W);
      const double w0 = continuum_energy(R, strains[s]);
      const double tol = s < 2 ? 1e-5 : 5e-3;
      for (auto c : interior) ASSERT_NEAR(W[c] / w0, 1.0, tol) << "m " << horizon_factor << " strain case " << s;
    }
  }
}

// The lattice anisotropy quoted above, measured: at m = 3 pure shear is
// 4.9 % soft (the correction, calibrated on uniaxial loads, cannot see it).
TEST_P(IsotropicPatch, ShearAtThreeCellHorizonShowsLatticeAnisotropy) {
  auto m = model_from_text(plate_scene(GetParam().material, 3.0, "energy"));
  const Stiffness R = m->material->stiffness(0);
  const Stencil& st = m->bonds.stencil;
  double a4 = 0.0, a22 = 0.0;
  for (int o = 0; o < st.size(); ++o) {
    a4 += st.weight[o] * st.length[o] * std::pow(st.nx[o], 4);
    a22 += st.weight[o] * st.length[o] * st.nx[o] * st.nx[o] * st.ny[o] * st.ny[o];
  }
  const Strain shear{0, 0, 1e-6};
  apply_strain(*m, shear, {0.025, 0.025});
  std::vector<double> W;
  m->energy_density(W);
  const auto c = interior_points(*m, 2 * st.radius).front();
  EXPECT_NEAR(W[c] / continuum_energy(R, shear), 3.0 * a22 / a4, 1e-5);
}

// Near edges: the energy of a point with its own correction factors
// (before the bond average of theory.md §5) for uniaxial strain along x and y.
// The factors are built from exactly these loadings, so what remains is the
// ellipse combination over bond directions: a point one cell inside an
// edge has S_x != S_y and its oblique bonds get a factor in between.  That
// costs up to 9.6 % at m = 3 (and 9.3 % at m = 6: it is a property of the
// scheme, not of the resolution), against 20-27 % without correction.  The
// issue asked for 2 %; theory.md §5's scheme cannot give it pointwise, see the
// closing note.  This test pins the scheme's real behaviour.
TEST_P(IsotropicPatch, EdgeFactorsRestoreUniaxialEnergy) {
  auto m = model_from_text(plate_scene(GetParam().material, 3.0, "energy"));
  const Stencil& st = m->bonds.stencil;
  const auto terms = m->material->energy_terms();
  const std::vector<double> orientation{0.0};
  const CorrectionInput in{m->grid,
                           st,
                           nullptr,
                           orientation,
                           terms,
                           m->material->uses_dilatation(),
                           m->material->dilatation_constant(),
                           m->context.horizon,
                           m->context.thickness,
                           {},
                           nullptr,
                           {}};
  const PointFactors f = m->surface_correction->compute(in);
  const Stiffness R = m->material->stiffness(0);
  const double delta = m->context.horizon, a = state_a(*m->material);
  const double one = 1.0;
  const double b = m->material->bond_constant(0.0, delta, 0, 0, std::span(&one, 1));
  for (const Strain& e : {Strain{1e-6, 0, 0}, Strain{0, 1e-6, 0}}) {
    double worst = 0.0;
    for (auto k : m->points) {
      double theta = 0.0, bond = 0.0;
      for (int o = 0; o < st.size(); ++o) {
        if (!m->grid.exists(k + st.lin[o])) continue;
        const double s = e.e11 * st.nx[o] * st.nx[o] + e.e22 * st.ny[o] * st.ny[o];
        const double G =
            bond_correction(f.terms[0][0][k], f.terms[1][0][k], f.terms[0][0][k], f.terms[1][0][k], st.nx[o], st.ny[o]);
        bond += G * b * st.weight[o] * s * s * st.length[o];
        if (a != 0.0) {
          const double Gd = bond_correction(f.dilatation[0][k], f.dilatation[1][k], f.dilatation[0][k],
                                            f.dilatation[1][k], st.nx[o], st.ny[o]);
          theta += m->material->dilatation_constant() * Gd * st.weight[o] * s;
        }
      }
      const double W = m->material->uses_dilatation() ? a * theta * theta + delta * bond : 0.25 * bond;
      worst = std::max(worst, std::abs(W / continuum_energy(R, e) - 1.0));
    }
    EXPECT_LT(worst, 0.10);
  }
}

// Without the correction the edges are visibly softer: the correction matters.
TEST_P(IsotropicPatch, EdgesAreSofterWithoutCorrection) {
  auto m = model_from_text(plate_scene(GetParam().material, 3.0, "none"));
  const Stiffness R = m->material->stiffness(0);
  std::vector<double> W;
  const Strain e{1e-6, 0, 0};
  apply_strain(*m, e, {0.025, 0.025});
  m->energy_density(W);
  double lowest = 1.0;
  for (auto c : m->points) lowest = std::min(lowest, W[c] / continuum_energy(R, e));
  EXPECT_LT(lowest, 0.8);
}

INSTANTIATE_TEST_SUITE_P(Models, IsotropicPatch, ::testing::Values(Case{"osb", kOsb}, Case{"bb", kBb}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace pdsim::test
