// The FEM reference solver (plugin `fem`, issue "Static validation and speed
// against error") against independent truths: the CalculiX solution of the
// s41 plate (reference/fem/*.csv) and closed-form uniform-strain solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/test_helpers.hpp"
#include "pdsim/compare/field_error.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/reference.hpp"
#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

std::shared_ptr<ReferenceSolver> fem_solver(const Scene& scene) {
  const Params p = scene.section("reference");
  return plugins().create<ReferenceSolver>(PluginKind::Reference, "fem", {p, scene.context()});
}

struct Solved {
  std::unique_ptr<Model> model;
  ReferenceSolution solution;
};

// Keeps the scene alive while the model is built and solved.
Solved solve_fem(const Scene& scene) {
  Solved s;
  s.model = Model::build(scene, plugins(), ModelNeeds{});
  s.solution = fem_solver(scene)->solve(*s.model);
  return s;
}

Solved solve_fem_text(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  return solve_fem(scene_from_text(toml, overrides));
}

// ---------------------------------------------------------------------------
// CalculiX (CPS8, 200 x 100 elements) on the s41 plate.

struct CalculixCase {
  double gamma_deg;
  const char* csv;
};
void PrintTo(const CalculixCase& c, std::ostream* os) {
  *os << "gamma " << c.gamma_deg << " deg, " << c.csv;
}

class FemVsCalculix : public ::testing::TestWithParam<CalculixCase> {};

TEST_P(FemVsCalculix, FieldWithinPointThreePercent) {
  const auto& c = GetParam();
  // The FEM does not depend on the horizon; a small one keeps the PD model's
  // set-up (bonds, surface correction) cheap.
  const Scene scene = load_scene(
      source_path("share/scenes/paper/s41_fe_single_static.toml"),
      {"material.orientation_deg=" + std::to_string(c.gamma_deg), "lattice.horizon_factor=1.5", "reference.type=fem"},
      plugins());
  Solved s = solve_fem(scene);
  const PointReference ref = read_reference_csv(source_path(std::string("tests/data/calculix/") + c.csv));
  ASSERT_EQ(ref.points.size(), 5151u);  // 101 x 51 nodes every 0.2 um
  const FieldError e = compare_with_points(*s.model, s.solution, ref);
  EXPECT_EQ(e.points, ref.points.size());
  EXPECT_EQ(e.skipped, 0u);
  EXPECT_LT(e.rel_l2, 3e-3) << "gamma " << c.gamma_deg << " deg";
  std::printf("[ fem      ] gamma %g deg: relative L2 vs CalculiX %.3e, %zu dofs, %.2f s\n", c.gamma_deg, e.rel_l2,
              s.solution.dofs, s.solution.wall_seconds);
  // The PD path of the comparison: a lattice field (here the FEM's own
  // values at the points, the clamp layers at rest) interpolated bilinearly
  // at the CSV points.  What remains is the interpolation error, O(dx^2).
  Model& m = *s.model;
  for (auto cell : m.points) {
    const bool body = m.grid.kind(cell) == PointKind::Material;
    m.fields.ux[cell] = body ? s.solution.ux[cell] : 0.0;
    m.fields.uy[cell] = body ? s.solution.uy[cell] : 0.0;
  }
  const FieldError lattice = compare_with_points(m, ref);
  EXPECT_EQ(lattice.points, ref.points.size());
  EXPECT_LT(lattice.rel_l2, 1e-3);
  std::printf("[ fem      ] gamma %g deg: its lattice values interpolated at the CSV points: relative L2 %.3e\n",
              c.gamma_deg, lattice.rel_l2);
  if (c.gamma_deg == 0.0) {
    // theory.md §12: ux(10 um, 0) = 22.418 nm.
    const Vec2 tip = s.solution.displacement_at({10.0e-6, 0.0});
    EXPECT_NEAR(tip.x, 22.418e-9, 22.418e-9 * 3e-3);
    EXPECT_NEAR(tip.y, 0.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(S41, FemVsCalculix,
                         ::testing::Values(CalculixCase{0.0, "fe_single_crystal_g0.csv"},
                                           CalculixCase{30.0, "fe_single_crystal_g30.csv"}),
                         [](const auto& info) {
                           return "gamma" + std::to_string(static_cast<int>(info.param.gamma_deg));
                         });

// ---------------------------------------------------------------------------
// A plate on rollers (u_x = 0 on the left edge, u_y = 0 on the bottom edge)
// under a uniform traction P on the right has the uniform stress
// sigma_xx = P, so u_x = P/E' x, u_y = -nu' P/E' y with the plane's
// effective constants: E' = E, nu' = nu (plane stress) and
// E' = E/(1 - nu^2), nu' = nu/(1 - nu) (plane strain).  Every element order
// reproduces a linear field exactly.

constexpr double kE = 200e9, kNu = 0.3, kP = 1.0e8;

std::string roller_plate(const std::string& plane, const std::string& material, const std::string& notch = "") {
  return R"(
[scene]
plane = ")" +
         plane + R"("
thickness = 1.0e-3
[lattice]
spacing = 1.0e-3
horizon_factor = 1.5
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [0.012, 0.008]
)" + notch +
         R"(
[material]
)" + material +
         R"(
density = 7800.0
[[boundary]]
name = "roller_x"
type = "fixed"
side = "left"
layers = 2
components = ["x"]
[[boundary]]
name = "roller_y"
type = "fixed"
side = "bottom"
layers = 1
components = ["y"]
[[boundary]]
name = "pull"
type = "traction"
side = "right"
traction = [1.0e8, 0.0]
[solver]
type = "adr"
[reference]
type = "fem"
)";
}

const std::string kIsotropic = "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3";

// Largest deviation from the closed form at the PD points and at the FEM
// nodes, relative to the largest displacement.
double roller_error(const Solved& s, double ex, double ey) {
  const Model& m = *s.model;
  double err = 0.0, umax = 0.0;
  auto check = [&](Vec2 p, Vec2 u) {
    const Vec2 exact{ex * p.x, ey * p.y};
    err = std::max(err, norm(u - exact));
    umax = std::max(umax, norm(exact));
  };
  for (auto c : m.points) {
    if (m.grid.kind(c) == PointKind::Material) check(m.grid.position(c), {s.solution.ux[c], s.solution.uy[c]});
  }
  const auto& nodes = s.solution.nodes;
  const auto& disp = nodes.arrays.at(0);
  EXPECT_EQ(disp.name, "displacement");
  EXPECT_EQ(disp.components, 3);
  for (std::size_t n = 0; n < nodes.positions.size(); ++n) {
    check(nodes.positions[n], {disp.values[3 * n], disp.values[3 * n + 1]});
  }
  return err / umax;
}

struct RollerCase {
  std::string plane, overrides_name;
  std::vector<std::string> overrides;
};
void PrintTo(const RollerCase& c, std::ostream* os) {
  *os << c.plane << " " << c.overrides_name;
}

class FemRollers : public ::testing::TestWithParam<RollerCase> {};

TEST_P(FemRollers, UniformStrainToRounding) {
  const auto& c = GetParam();
  const Solved s = solve_fem_text(roller_plate(c.plane, kIsotropic), c.overrides);
  const bool stress = c.plane == "stress";
  const double Ep = stress ? kE : kE / (1.0 - kNu * kNu), nup = stress ? kNu : kNu / (1.0 - kNu);
  const double err = roller_error(s, kP / Ep, -nup * kP / Ep);
  EXPECT_LT(err, 1e-11);
  std::printf("[ fem      ] rollers, plane %s, %s: largest error / largest displacement %.1e\n", c.plane.c_str(),
              c.overrides_name.c_str(), err);
}

INSTANTIATE_TEST_SUITE_P(
    Elements, FemRollers,
    ::testing::Values(RollerCase{"stress", "q8", {}}, RollerCase{"strain", "q8", {}},
                      RollerCase{"stress", "q4", {"reference.order=1"}},
                      RollerCase{"strain", "q9_refined", {"reference.quadratic=q9", "reference.refine=2"}},
                      RollerCase{"stress", "q4_refined", {"reference.order=1", "reference.refine=3"}}),
    [](const auto& info) { return info.param.plane + "_" + info.param.overrides_name; });

// A traction given on a region of points (here the outermost column)
// instead of a side loads the one face all its points have on the outline.
TEST(FemRollers, RegionTraction) {
  const Solved s = solve_fem_text(edited(roller_plate("stress", kIsotropic), "side = \"right\"\ntraction",
                                         "region = { min = [0.011, 0.0], max = [0.012, 0.008] }\ntraction"));
  EXPECT_EQ(s.model->boundaries.back().cells.size(), 8u);
  EXPECT_LT(roller_error(s, kP / kE, -kNu * kP / kE), 1e-11);
}

// The same for a cubic crystal at 0 and 45 deg, where R16 = R26 = 0: the
// uniaxial stress P gives eps = S P with S the inverse of the 2 x 2 normal
// block of R(gamma) (theory.md §2), computed here from the cubic constants alone.
TEST(FemRollers, OrthotropicCubicCrystal) {
  const double C11 = 231.4e9, C12 = 134.7e9, C44 = 116.4e9;
  const std::string fe = "type = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\n";
  for (double gamma : {0.0, 45.0}) {
    for (const std::string plane : {"stress", "strain"}) {
      const Solved s = solve_fem_text(roller_plate(plane, fe + "orientation_deg = " + std::to_string(gamma)));
      double Q11 = C11, Q12 = C12;
      if (plane == "stress") {
        Q11 = C11 - C12 * C12 / C11;
        Q12 = C12 - C12 * C12 / C11;
      }
      const double mu = Q11 - Q12 - 2.0 * C44, s2 = gamma == 0.0 ? 0.0 : 1.0;
      const double R11 = Q11 - mu * s2 / 2.0, R12 = Q12 + mu * s2 / 2.0;
      const double det = R11 * R11 - R12 * R12;
      EXPECT_LT(roller_error(s, kP * R11 / det, -kP * R12 / det), 1e-10) << plane << " " << gamma;
    }
  }
}

// A 2 x 2-cell notch in the middle of the loaded edge.
const std::string kNotch = R"(
[[body.cutout]]
shape = "square"
center = [0.012, 0.004]
size = 0.002
opening = "-x"
)";

// Plane strain against plane stress: for an isotropic material the plane
// strain solution with (E, nu) is the plane stress solution with
// (E/(1 - nu^2), nu/(1 - nu)), on any geometry and load (here the clamped,
// notched plate, whose field is far from uniform).
TEST(FemPlaneStrain, EqualsPlaneStressWithEffectiveConstants) {
  auto clamp = [](const std::string& scene) {
    // Left edge clamped in both components, no bottom roller.
    return edited(edited(scene, "components = [\"x\"]", "components = [\"x\", \"y\"]"),
                  "[[boundary]]\nname = \"roller_y\"\ntype = \"fixed\"\nside = \"bottom\"\nlayers = 1\n"
                  "components = [\"y\"]\n",
                  "");
  };
  const Solved strain = solve_fem_text(clamp(roller_plate("strain", kIsotropic, kNotch)));
  const std::string effective = "type = \"osb_isotropic\"\nyoungs_modulus = " + format_real(kE / (1.0 - kNu * kNu)) +
                                "\npoisson_ratio = " + format_real(kNu / (1.0 - kNu));
  const Solved stress = solve_fem_text(clamp(roller_plate("stress", effective, kNotch)));
  const Model& m = *strain.model;
  std::size_t voids = 0, compared = 0;
  ErrorSum sum;
  for (std::size_t c = 0; c < m.grid.cells(); ++c) {
    const auto cell = static_cast<std::ptrdiff_t>(c);
    if (m.grid.kind(cell) != PointKind::Material) {
      voids += std::isnan(strain.solution.ux[c]) ? 1 : 0;
      continue;
    }
    sum.add({strain.solution.ux[c], strain.solution.uy[c]}, {stress.solution.ux[c], stress.solution.uy[c]});
    ++compared;
  }
  EXPECT_EQ(voids, m.grid.cells() - m.material_points());  // NaN off the body
  EXPECT_EQ(compared, 12u * 8u - 2u * 2u);                 // the notch removes 2 x 2 cells
  const FieldError e = sum.result();
  EXPECT_LT(e.rel_l2, 1e-10);
  // Plane strain is stiffer than plane stress with the same E and nu.
  const Solved stress_same = solve_fem_text(clamp(roller_plate("stress", kIsotropic, kNotch)));
  const Vec2 tip_strain = strain.solution.displacement_at({0.012, 0.0});
  const Vec2 tip_stress = stress_same.solution.displacement_at({0.012, 0.0});
  EXPECT_GT(tip_strain.x, 0.0);
  EXPECT_LT(tip_strain.x, tip_stress.x);
}

// The two linear solvers are independent code (the multifrontal one of the
// plugin, Eigen's SimplicialLDLT) and must agree on a plate with a notch and
// a hole, where nested dissection meets missing nodes, with Q9 elements
// refined twice.
TEST(FemSolvers, MultifrontalMatchesSimplicial) {
  const std::string cutouts = kNotch + R"(
[[body.cutout]]
shape = "circle"
center = [0.005, 0.0045]
size = 0.0021
)";
  const std::string scene = roller_plate("stress", kIsotropic, cutouts);
  const std::vector<std::string> q9 = {"reference.quadratic=q9", "reference.refine=2"};
  std::vector<std::string> simplicial = q9;
  simplicial.push_back("reference.solver=simplicial");
  const Solved a = solve_fem_text(scene, q9), b = solve_fem_text(scene, simplicial);
  ASSERT_EQ(a.solution.dofs, b.solution.dofs);
  EXPECT_LT(a.model->material_points(), 12u * 8u - 4u - 12u);  // the hole removes at least 12 cells
  ErrorSum sum;
  const auto& ua = a.solution.nodes.arrays.at(0).values;
  const auto& ub = b.solution.nodes.arrays.at(0).values;
  ASSERT_EQ(ua.size(), ub.size());
  for (std::size_t k = 0; k + 2 < ua.size(); k += 3) sum.add({ua[k], ua[k + 1]}, {ub[k], ub[k + 1]});
  EXPECT_LT(sum.result().rel_l2, 1e-11);
}

// ---------------------------------------------------------------------------
// What the reference refuses.

TEST(FemRefuses, VelocityBoundary) {
  const Scene sc = scene_from_text(edited(roller_plate("stress", kIsotropic),
                                          "type = \"traction\"\nside = \"right\"\ntraction = [1.0e8, 0.0]",
                                          "type = \"velocity\"\nside = \"right\"\nvelocity = [1.0, 0.0]"));
  const auto model = Model::build(sc, plugins(), ModelNeeds{});
  try {
    (void)fem_solver(sc)->solve(*model);
    FAIL() << "a velocity boundary was accepted";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()), "static");
    EXPECT_CONTAINS(std::string(e.what()), "pull");
  }
}

TEST(FemRefuses, RigidBodyMotion) {
  // Rollers in x only: the plate can slide in y.
  const Scene sc =
      scene_from_text(edited(roller_plate("stress", kIsotropic), "components = [\"y\"]", "components = [\"x\"]"));
  const auto model = Model::build(sc, plugins(), ModelNeeds{});
  try {
    (void)fem_solver(sc)->solve(*model);
    FAIL() << "a singular problem was solved";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()), "rigid-body");
  }
}

}  // namespace
}  // namespace pdsim::test
