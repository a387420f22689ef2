// Patch tests of the moment-matching surface correction (theory.md §5.2):
// with it, every point that did not fall back to the scalar rule has the
// energy density of the model's own continuum for every homogeneous strain,
// edges, corners, cut-outs, pre-crack faces, fictitious layers and grain
// boundaries included.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "pdsim/materials/bond_model.hpp"
#include "physics/patch_helpers.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

const char* const kFe = "C11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\n";
const char* const kCu = "C11 = 168.4e9\nC12 = 121.4e9\nC44 = 75.4e9\ndensity = 8960.0\n";

struct Material4 {
  std::string name, keys;
  bool cubic;
};

const std::vector<Material4>& materials() {
  static const std::vector<Material4> m = {
      {"osb_isotropic", "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.25\ndensity = 7800.0\n",
       false},
      {"bb_isotropic", "type = \"bb_isotropic\"\nyoungs_modulus = 200e9\ndensity = 7800.0\n", false},
      {"osb_cubic", std::string("type = \"osb_cubic\"\n") + kFe, true},
      {"bb_cubic", std::string("type = \"bb_cubic\"\n") + kFe, true},
      // Copper (A = 3.21) needs the cubic harmonic cos(8 psi) (theory.md §3.2):
      // the correction must make its points exact with the full b(psi).
      {"osb_cubic_copper", std::string("type = \"osb_cubic\"\n") + kCu, true},
  };
  return m;
}

// A 30 x 20 plate with a circular hole, a pre-crack, a clamped (fictitious)
// left edge, at m = 3: every kind of surface the correction must handle.
// Without `surfaces`: a plain 40 x 40 plate, for the interior force.
std::string patch_scene(const Material4& mat, double gamma_deg, const std::string& plane, bool grains,
                        bool surfaces = true) {
  std::string s = R"(
[scene]
plane = ")" + plane +
                  R"("
thickness = 1.0e-3
[lattice]
spacing = 1.0e-3
horizon_factor = 3.0
[body]
shape = "rectangle"
min = [0.0, 0.0]
)";
  if (surfaces) {
    s += R"(max = [0.030, 0.020]
[[body.cutout]]
name = "hole"
shape = "circle"
center = [0.019, 0.010]
size = 0.0035
[[crack]]
name = "precrack"
from = [0.004, 0.0135]
to = [0.011, 0.0135]
)";
  } else {
    s += "max = [0.040, 0.040]\n";
  }
  s += "[material]\n" + mat.keys;
  if (mat.cubic && !grains) s += "orientation_deg = " + std::to_string(gamma_deg) + "\n";
  if (grains) {
    s += "[microstructure]\ntype = \"layers\"\ndirection = \"x\"\ncount = 2\norientation_deg = [" +
         std::to_string(gamma_deg) + ", " + std::to_string(gamma_deg + 40.0) + "]\n";
  }
  s += R"(
[corrections]
surface = "moment"
[[boundary]]
name = "clamp"
type = "fixed"
side = "left"
layers = 3
[solver]
type = "velocity_verlet"
steps = 0
)";
  return s;
}

double state_a(const Material& m) {
  const auto* s = dynamic_cast<const StateBasedMaterial*>(&m);
  return s ? s->a() : 0.0;
}

// The model's own bulk continuum energy density of point grain `grain`:
// continuum terms by the disc integral, lattice terms (bb_cubic's Type-2
// bonds) by the sum over a complete bulk family (theory.md §5.2).
double own_continuum_energy(const Model& m, const Strain& e, int grain) {
  const Material& mat = *m.material;
  const auto terms = mat.energy_terms();
  const double h = m.context.thickness, delta = m.context.horizon;
  const bool sb = mat.uses_dilatation();
  const double scale = sb ? delta : 0.25;
  double w = 0.0;
  for (std::size_t t = 0; t < terms.size(); ++t) {
    double G[8] = {};
    G[t] = 1.0;
    if (terms[t].continuum_reference) {
      constexpr int kPoints = 1440;
      double sum = 0.0;
      for (int i = 0; i < kPoints; ++i) {
        const double phi = 2.0 * std::numbers::pi * i / kPoints;
        const double nx = std::cos(phi), ny = std::sin(phi);
        const double s = e.e11 * nx * nx + e.e22 * ny * ny + e.g12 * nx * ny;
        sum += mat.bond_constant(phi, delta, grain, grain, G) * s * s;
      }
      w += scale * h * std::pow(delta, 3) / 3.0 * sum * 2.0 * std::numbers::pi / kPoints;
    } else {
      const Stencil& st = m.bonds.stencil;
      for (int o = 0; o < st.size(); ++o) {
        const double nx = st.nx[o], ny = st.ny[o];
        const double s = e.e11 * nx * nx + e.e22 * ny * ny + e.g12 * nx * ny;
        w += scale * mat.bond_constant(st.phi[st.canonical[o]], st.length[o], grain, grain, G) * st.weight[o] *
             st.length[o] * s * s;
      }
    }
  }
  if (sb) w += state_a(mat) * (e.e11 + e.e22) * (e.e11 + e.e22);
  return w;
}

struct PatchCase {
  std::size_t material;
  double gamma;
  std::string plane;
  bool grains;
};

std::string case_name(const ::testing::TestParamInfo<PatchCase>& info) {
  const PatchCase& c = info.param;
  std::string n = materials()[c.material].name + "_gamma" + std::to_string(static_cast<int>(c.gamma * 10)) + "_" +
                  c.plane + (c.grains ? "_bicrystal" : "");
  return n;
}

class MomentPatch : public ::testing::TestWithParam<PatchCase> {};

// At every point that did not fall back: W_k = the model's own continuum
// energy density within 1e-9 (the strain is 1e-10, so the nonlinear
// kinematics differ from the linear ones by 1e-10 relative).  Fallback
// points are counted and their worst error is printed.
TEST_P(MomentPatch, PointEnergyExactForEveryHomogeneousStrain) {
  const PatchCase& pc = GetParam();
  const Material4& mat = materials()[pc.material];
  auto m = model_from_text(patch_scene(mat, pc.gamma, pc.plane, pc.grains));
  ASSERT_FALSE(m->bonds.weights.empty());
  ASSERT_EQ(m->correction_fallback.size(), m->grid.cells());
  std::size_t checked = 0, fallback = 0;
  double worst = 0.0, worst_fallback = 0.0;
  for (const auto& e : patch_strains(1e-10)) {
    apply_strain(*m, e, {0.015, 0.010});
    std::vector<double> W;
    m->energy_density(W);
    const double ref_grain[2] = {own_continuum_energy(*m, e, 0), pc.grains ? own_continuum_energy(*m, e, 1) : 0.0};
    for (auto c : m->points) {
      const double ref = ref_grain[m->grain_of(c)];
      const double err = std::abs(W[c] / ref - 1.0);
      if (m->correction_fallback[c]) {
        worst_fallback = std::max(worst_fallback, err);
        continue;
      }
      worst = std::max(worst, err);
      ++checked;
    }
  }
  for (auto c : m->points) fallback += m->correction_fallback[c];
  std::cout << "[ moment ] " << case_name({pc, 0}) << ": " << m->points.size() << " points, " << fallback
            << " fell back; worst error " << worst << " exact points, " << worst_fallback << " fallback points\n";
  EXPECT_GT(checked, 5 * (m->points.size() - fallback) - 1);
  EXPECT_LT(worst, 1e-9);
  // The scalar rule is confined to the corners of the plate, the pre-crack
  // tips and the hole's rim: a few percent of the points at most.
  EXPECT_LT(fallback, m->points.size() / 10);
}

// The linearised dilatation is tr(eps) at every state-based point that did
// not fall back (step 1 of theory.md §5.2).
TEST_P(MomentPatch, DilatationIsTheTrace) {
  const PatchCase& pc = GetParam();
  const Material4& mat = materials()[pc.material];
  auto m = model_from_text(patch_scene(mat, pc.gamma, pc.plane, pc.grains));
  if (!m->material->uses_dilatation()) {
    EXPECT_FALSE(m->bonds.weights.has_dilatation()) << "a bond-based model has no dilatation weight";
    return;
  }
  for (const auto& e : patch_strains(1e-10)) {
    apply_strain(*m, e, {0.015, 0.010});
    m->internal_force(false);
    for (auto c : m->points) {
      if (m->correction_fallback[c]) continue;
      EXPECT_NEAR(m->fields.theta[c], e.e11 + e.e22, 1e-9 * 1e-10) << "point " << c;
    }
  }
}

// Far from every surface the internal force of a linear field vanishes, as
// without the correction (interior weights are those of the full family).
TEST_P(MomentPatch, InteriorForceVanishesForLinearFields) {
  const PatchCase& pc = GetParam();
  auto m = model_from_text(patch_scene(materials()[pc.material], pc.gamma, pc.plane, pc.grains, false));
  const auto interior = interior_points(*m, 3 * m->bonds.stencil.radius);
  ASSERT_GT(interior.size(), 200u);
  for (const auto& e : patch_strains(1e-6)) {
    apply_strain(*m, e, {0.020, 0.020});
    m->internal_force(false);
    double fmax = 0.0, fin = 0.0;
    for (auto c : m->points) fmax = std::max(fmax, std::hypot(m->fields.fx[c], m->fields.fy[c]));
    for (auto c : interior) {
      if (pc.grains && std::abs(m->grid.position(c).x - 0.020) < 4 * m->context.horizon) continue;
      fin = std::max(fin, std::hypot(m->fields.fx[c], m->fields.fy[c]));
    }
    ASSERT_GT(fmax, 0.0);
    EXPECT_LT(fin, 1e-9 * fmax);
  }
}

std::vector<PatchCase> patch_cases() {
  std::vector<PatchCase> out;
  for (std::size_t mat = 0; mat < materials().size(); ++mat) {
    for (double g : {0.0, 22.5, 30.0}) {
      if (!materials()[mat].cubic && g != 0.0) continue;
      out.push_back({mat, g, "stress", false});
      if (g != 22.5) out.push_back({mat, g, "strain", false});
    }
  }
  out.push_back({2, 30.0, "stress", true});  // osb_cubic bicrystal: the grain-boundary harmonic mean
  out.push_back({3, 0.0, "stress", true});   // bb_cubic bicrystal (0 / 40 deg)
  out.push_back({4, 30.0, "stress", true});  // copper bicrystal: each grain's b(psi - gamma) with harmonics
  return out;
}

INSTANTIATE_TEST_SUITE_P(Models, MomentPatch, ::testing::ValuesIn(patch_cases()), case_name);

}  // namespace
}  // namespace pdsim::test
