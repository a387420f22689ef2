// Hard cases (issue "Robustness", item 6): each one runs correctly, judged
// against a closed form or a conservation law, or is refused clearly.
//
// The Zener ratio hard case of the paper's form (harmonics = "off": A = 2.99 runs, A = 3.01 refused, copper's
// message) is tested in tests/physics/cubic_model_test.cpp
// (OsbCubic.ZenerRatioAboveThreeIsRefusedWithAnExplanation) and not repeated
// here; bb_cubic's negative c2 next to it (BbCubic.NegativeTypeTwoConstantIsRefused).
#include <gtest/gtest.h>

#include <cmath>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/util/eigen.hpp"
#include "pdsim/util/format.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

const std::string kFe =
    "type = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\n"
    "fracture_toughness = 58.4e6\n";
const std::string kSteel =
    "type = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\n"
    "fracture_toughness = 50.0e6\n";

// A rectangle of nx x ny cells of spacing dx, with the given tables.
std::string rectangle(int nx, int ny, double dx, double m, const std::string& material, const std::string& rest) {
  std::string s = "[scene]\nthickness = 1.0e-3\n[lattice]\nspacing = ";
  s.append(format_real(dx)).append("\nhorizon_factor = ").append(format_real(m));
  s.append("\n[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [");
  s.append(format_real(nx * dx)).append(", ").append(format_real(ny * dx)).append("]\n[material]\n");
  s.append(material).append(rest);
  return s;
}

// Left and bottom edges on rollers, traction P along x on the right edge:
// the exact solution is the uniform strain eps = R^-1 (P, 0, 0).
std::string on_rollers(double P) {
  return "[[boundary]]\nname = \"left\"\ntype = \"fixed\"\nside = \"left\"\ncomponents = [\"x\"]\nlayers = 0\n"
         "[[boundary]]\nname = \"bottom\"\ntype = \"fixed\"\nside = \"bottom\"\ncomponents = [\"y\"]\nlayers = 0\n"
         "[[boundary]]\nname = \"pull\"\ntype = \"traction\"\nside = \"right\"\ntraction = [" +
         format_real(P) + ", 0.0]\n[output]\nframes = false\n";
}

struct Ran {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
  int code = -1;
};
Ran run(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const OneThread one;
  Ran r;
  r.scene = std::make_unique<Scene>(scene_from_text(text, overrides));
  RunOptions o;
  o.quiet = true;
  o.write_outputs = false;
  r.sim = std::make_unique<Simulation>(*r.scene, plugins(), o);
  r.code = r.sim->run();
  return r;
}

// The closed form: the uniform strain (exx, eyy, gxy) = R^-1 (P, 0, 0) of a
// plate on rollers pulled by the traction P along x.
Eigen::Vector3d uniaxial_strain(const Model& m, double P) {
  const Stiffness R = m.material->stiffness(0);
  Eigen::Matrix3d C;
  C << R.R11, R.R12, R.R16, R.R12, R.R22, R.R26, R.R16, R.R26, R.R66;
  return C.inverse() * Eigen::Vector3d(P, 0, 0);
}

// The uniform strain of the plate on rollers, and the one measured in its
// interior (least-squares slopes of ux over x and uy over y, more than a
// horizon from every edge).
struct Strains {
  double exx = 0, eyy = 0, measured_xx = 0, measured_yy = 0;
};
Strains interior_strains(Model& m, double P) {
  const Eigen::Vector3d eps = uniaxial_strain(m, P);
  const Box b = m.body.bounds();
  const double margin = m.context.horizon + m.grid.dx();
  double sx = 0, sxx = 0, su = 0, sxu = 0, sy = 0, syy = 0, sv = 0, syv = 0;
  int n = 0;
  for (auto c : m.points) {
    const Vec2 x = m.grid.position(c);
    if (x.x < b.min.x + margin || x.x > b.max.x - margin || x.y < b.min.y + margin || x.y > b.max.y - margin) continue;
    ++n;
    sx += x.x, sxx += x.x * x.x, su += m.fields.ux[c], sxu += x.x * m.fields.ux[c];
    sy += x.y, syy += x.y * x.y, sv += m.fields.uy[c], syv += x.y * m.fields.uy[c];
  }
  Strains s;
  s.exx = eps(0);
  s.eyy = eps(1);
  s.measured_xx = (n * sxu - sx * su) / (n * sxx - sx * sx);
  s.measured_yy = (n * syv - sy * sv) / (n * syy - sy * sy);
  return s;
}

// Relative L2 distance of the solution from the uniform strain state.
double uniform_strain_error(Model& m, double P) {
  const Eigen::Vector3d eps = uniaxial_strain(m, P);
  const Vec2 x0 = m.grid.position(m.points.front());
  double num = 0.0, den = 0.0;
  for (auto c : m.points) {
    const Vec2 x = m.grid.position(c) - x0;
    const double ex = eps(0) * x.x, ey = eps(1) * x.y;
    num += std::pow(m.fields.ux[c] - ex, 2) + std::pow(m.fields.uy[c] - ey, 2);
    den += ex * ex + ey * ey;
  }
  return std::sqrt(num / den);
}

// dt = 0.95 of the stable step for 20,000 steps: velocity Verlet stays
// bounded and conserves energy.  A tiny bar, clamped on the left, with a
// traction that ramps up over 2,000 steps and then holds: kinetic plus
// strain energy equals the external work to 1 % all along, the balance
// shows no drift between the first and the last thousand steps, and the
// displacement stays within twice the static value P L / E.
TEST(HardCases, NinetyFivePercentOfTheStableStepFor20000Steps) {
  const double dx = 1.0e-3, P = 1.0e8, E = 200.0e9;
  const int nx = 12, ny = 6;
  const std::string bar =
      rectangle(nx, ny, dx, 3.0, kSteel,
                "[[boundary]]\nname = \"clamp\"\ntype = \"fixed\"\nside = \"left\"\n"
                "[[boundary]]\nname = \"pull\"\ntype = \"traction\"\nside = \"right\"\ntraction = [1.0e8, 0.0]\n"
                "[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n[output]\nframes = false\nenergy_every = 10\n");
  const double stable = run(bar).sim->summary().dt_stable;
  ASSERT_GT(stable, 0.0);
  const double dt = 0.95 * stable;
  Ran r = run(
      bar, {"solver.steps=20000", "solver.dt=" + format_real(dt), "boundary.pull.ramp_time=" + format_real(2000 * dt)});
  ASSERT_EQ(r.code, 0);
  const auto& rows = r.sim->energy_rows();
  ASSERT_GE(rows.size(), 2000u);
  double wmax = 0.0;
  for (const auto& row : rows) wmax = std::max(wmax, row.external_work);
  ASSERT_GT(wmax, 0.0);
  double worst = 0.0, early = 0.0, late = 0.0;
  std::size_t n_early = 0, n_late = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double balance = (rows[i].kinetic + rows[i].strain - rows[i].external_work) / wmax;
    if (rows[i].external_work > 1e-3 * wmax) worst = std::max(worst, std::abs(balance));
    const double t_steps = rows[i].time / dt;
    if (t_steps > 2000 && t_steps <= 3000) early += balance, ++n_early;
    if (t_steps > 19000) late += balance, ++n_late;
  }
  EXPECT_LT(worst, 0.01);
  ASSERT_GT(n_early, 0u);
  ASSERT_GT(n_late, 0u);
  EXPECT_LT(std::abs(late / n_late - early / n_early), 0.01) << "energy drift over 17,000 steps";
  double umax = 0.0;
  for (auto c : r.sim->model().points) umax = std::max(umax, std::abs(r.sim->model().fields.ux[c]));
  EXPECT_GT(umax, 0.0);
  EXPECT_LT(umax, 2.0 * P * (nx * dx) / E);
}

// m = 1.5 and m = 10 (families of 12 and of 344 neighbours) on the plate on
// rollers, against its uniform strain.  The bulk response is what the
// horizon must get right: the strains inside, more than a horizon from the
// edges.  At m = 10 both are within 3 % (measured 1.4 %); the whole field is
// within 15 % (measured 11 %: the boundary layer is a horizon deep, here a
// twelfth of the plate).  At m = 1.5 the family is too small to be
// isotropic: exx, which the surface correction calibrates, is within 5 %
// (measured 3 %), the Poisson contraction eyy within 25 % (measured 18 %;
// cf. the 7 % of m = 3 in isotropic_patch_test.cpp), with the energy method:
// a family of 12 has four directions, too few for the five fourth moments
// of the moment correction, whose every point then falls back to the scalar
// rule (and says so).  At m = 10 the moment correction applies.
TEST(HardCases, HorizonFactorsOnePointFiveAndTen) {
  const double P = 50.0e6;
  const std::string iso = "type = \"osb_isotropic\"\nyoungs_modulus = 200.0e9\npoisson_ratio = 0.3\ndensity = 7800.0\n";
  struct Case {
    double m;
    int nx;
    double exx, eyy, l2;
    const char* surface;
  };
  for (const Case& k : {Case{1.5, 60, 0.05, 0.25, 0.06, "energy"}, Case{10.0, 120, 0.03, 0.03, 0.15, "moment"}}) {
    SCOPED_TRACE(k.m);
    Ran r = run(rectangle(k.nx, k.nx / 2, 1.0e-3, k.m, iso,
                          on_rollers(P) + "[corrections]\nsurface = \"" + k.surface +
                              "\"\n[solver]\ntype = \"cg_static\"\ntolerance = 1.0e-10\n"));
    ASSERT_EQ(r.code, 0);
    EXPECT_TRUE(r.sim->summary().converged);
    const Strains s = interior_strains(r.sim->model(), P);
    EXPECT_NEAR(s.measured_xx / s.exx, 1.0, k.exx);
    EXPECT_NEAR(s.measured_yy / s.eyy, 1.0, k.eyy);
    EXPECT_LT(uniform_strain_error(r.sim->model(), P), k.l2);
  }
  // The moment correction at m = 1.5: every point falls back, and the run says so.
  Ran r =
      run(rectangle(60, 30, 1.0e-3, 1.5, iso, on_rollers(P) + "[solver]\ntype = \"cg_static\"\ntolerance = 1.0e-10\n"));
  EXPECT_EQ(r.sim->model().correction_fallback_points, r.sim->model().points.size());
  bool warned = false;
  for (const auto& w : r.sim->summary().warnings) warned = warned || w.find("fell back") != std::string::npos;
  EXPECT_TRUE(warned);
}

// 1e-12 deg is 0 deg for every purpose: osb_cubic gives the same solution
// (to rounding), bb_cubic still finds its Type-2 bonds (exact lattice
// directions within its angular tolerance) and does not warn.
TEST(HardCases, OrientationOfOneTrillionthOfADegree) {
  const double P = 50.0e6;
  const std::string cg = on_rollers(P) + "[solver]\ntype = \"cg_static\"\ntolerance = 1.0e-11\n";
  const std::string fe = kFe;
  for (const char* type : {"osb_cubic", "bb_cubic"}) {
    SCOPED_TRACE(type);
    const std::string material = edited(fe, "osb_cubic", type);
    Ran zero = run(rectangle(40, 20, 1.0e-3, 3.0, material + "orientation_deg = 0.0\n", cg));
    Ran tiny = run(rectangle(40, 20, 1.0e-3, 3.0, material + "orientation_deg = 1.0e-12\n", cg));
    ASSERT_EQ(zero.code, 0);
    ASSERT_EQ(tiny.code, 0);
    Model& a = zero.sim->model();
    Model& b = tiny.sim->model();
    double diff = 0.0, umax = 0.0;
    for (auto c : a.points) {
      diff = std::max(diff, std::hypot(a.fields.ux[c] - b.fields.ux[c], a.fields.uy[c] - b.fields.uy[c]));
      umax = std::max(umax, std::hypot(a.fields.ux[c], a.fields.uy[c]));
    }
    ASSERT_GT(umax, 0.0);
    EXPECT_LT(diff / umax, 1e-8);
    EXPECT_EQ(a.figures, b.figures);  // bb_cubic: the same Type-2 bond count
    for (const auto& w : b.warnings) EXPECT_EQ(w.find("Type-2"), std::string::npos) << w;
  }
}

// A polycrystal pulled apart: grain-boundary coefficient 0.1 makes the
// boundaries ten times weaker than the grains, 10 ten times stronger
// (theory.md §6, eq. 29).  Both run; the first breaks mostly along boundaries,
// the second mostly through grains (measured: 100 % and 2 % of the broken
// bonds join two grains).
TEST(HardCases, GrainBoundaryCoefficientsPointOneAndTen) {
  const std::string text = rectangle(
      30, 30, 1.0e-4, 3.0, kFe,
      "[microstructure]\ntype = \"voronoi_sobol\"\ngrains = 9\norientation_range_deg = [-45.0, 45.0]\n"
      "grain_boundary_coefficient = 1.0\n"
      "[damage]\ntype = \"critical_stretch\"\n"
      "[[damage.no_fail]]\nside = \"left\"\nwidth = 3.0e-4\n[[damage.no_fail]]\nside = \"right\"\nwidth = 3.0e-4\n"
      "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-20.0, 0.0]\n"
      "components = [\"x\"]\n"
      "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [20.0, 0.0]\n"
      "components = [\"x\"]\n"
      "[solver]\ntype = \"velocity_verlet\"\nsteps = 900\n[output]\nframes = false\n");
  double fraction[2] = {-1, -1};
  int k = 0;
  for (const char* gbc : {"0.1", "10.0"}) {
    SCOPED_TRACE(gbc);
    Ran r = run(text, {std::string("microstructure.grain_boundary_coefficient=") + gbc});
    ASSERT_EQ(r.code, 0);
    const CrackSummary& c = r.sim->summary().crack;
    EXPECT_GT(c.broken_bonds, 100u) << "the plate must break";
    fraction[k++] = c.intergranular_fraction;
  }
  EXPECT_GT(fraction[0], 0.5) << "GBC 0.1: intergranular";
  EXPECT_LT(fraction[1], 0.1) << "GBC 10: transgranular";
}

// Grains smaller than a horizon (theory.md §9: a grain should hold more than
// pi m^2 points): the model is built and warns, naming the rule.
TEST(HardCases, GrainsSmallerThanAHorizonWarn) {
  const OneThread one;
  auto m = model_from_text(rectangle(40, 20, 1.0e-4, 3.0, kFe,
                                     "[microstructure]\ntype = \"voronoi_sobol\"\ngrains = 100\n"
                                     "[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n"),
                           true);
  bool warned = false;
  for (const auto& w : m->warnings) warned = warned || w.find("fewer points than a horizon") != std::string::npos;
  EXPECT_TRUE(warned);
  m->internal_force(false);
  for (auto c : m->points) ASSERT_TRUE(std::isfinite(m->fields.fx[c]));
}

// 10,000 grains: on a lattice of 50,000 points they are built (5 points a
// grain, with the small-grain warning) and the model evaluates; on one of
// 2,000 points they cannot each hold a point, and the scene is refused at
// the key, naming the file.
TEST(HardCases, TenThousandGrains) {
  const std::string micro =
      "[microstructure]\ntype = \"voronoi_sobol\"\ngrains = 10000\n"
      "[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n";
  const OneThread one;
  auto m = model_from_text(rectangle(250, 200, 1.0e-4, 3.0, kFe, micro), true);
  double grains = 0.0;
  for (const auto& [k, v] : m->figures) {
    if (k == "grains") grains = v;
  }
  EXPECT_EQ(grains, 10000.0);
  EXPECT_EQ(m->orientation_deg.size(), 10000u);
  bool warned = false;
  for (const auto& w : m->warnings) warned = warned || w.find("fewer points than a horizon") != std::string::npos;
  EXPECT_TRUE(warned);
  m->internal_force(false);
  for (auto c : m->points) ASSERT_TRUE(std::isfinite(m->fields.fx[c]) && m->fields.fx[c] == 0.0);
  try {
    model_from_text(rectangle(50, 40, 1.0e-4, 3.0, kFe, micro), true);
    FAIL() << "10,000 grains on 2,000 points were accepted";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "test.toml:");
    EXPECT_CONTAINS(e.what(), "microstructure.grains");
  }
}

// A notch whose tip is within one horizon of the opposite edge: a ligament
// of two rows of points.  The static plate runs, is much softer than the
// plate without the notch, and under a pull its first damage is in the
// ligament.
TEST(HardCases, NotchTipWithinAHorizonOfTheOppositeEdge) {
  const double dx = 1.0e-3, P = 1.0e7;
  // 40 x 20 mm, m = 3 (delta = 3 mm); the notch rises from the bottom edge
  // to y = 18 mm, 8 mm wide (wider than two horizons: no bond spans it).
  const std::string notch = "[[body.cutout]]\nshape = \"rectangle\"\nmin = [0.016, -0.001]\nmax = [0.024, 0.018]\n";
  const std::string clamp_pull =
      "[[boundary]]\nname = \"clamp\"\ntype = \"fixed\"\nside = \"left\"\n"
      "[[boundary]]\nname = \"pull\"\ntype = \"traction\"\nside = \"right\"\ntraction = [" +
      format_real(P) + ", 0.0]\n[solver]\ntype = \"cg_static\"\ntolerance = 1.0e-10\n[output]\nframes = false\n";
  const std::string iso =
      "type = \"osb_isotropic\"\nyoungs_modulus = 200.0e9\npoisson_ratio = 0.3\ndensity = 7800.0\n"
      "fracture_toughness = 50.0e6\n";
  auto right_edge_ux = [](Model& m) {
    double x_right = -1e300, ux = 0.0;
    for (auto c : m.points) x_right = std::max(x_right, m.grid.position(c).x);
    int n = 0;
    for (auto c : m.points) {
      if (m.grid.position(c).x == x_right) ux += m.fields.ux[c], ++n;
    }
    return ux / n;
  };
  Ran plain = run(rectangle(40, 20, dx, 3.0, iso, clamp_pull));
  Ran notched = run(rectangle(40, 20, dx, 3.0, iso, notch + clamp_pull));
  ASSERT_EQ(plain.code, 0);
  ASSERT_EQ(notched.code, 0);
  EXPECT_TRUE(notched.sim->summary().converged);
  const double u_plain = right_edge_ux(plain.sim->model()), u_notched = right_edge_ux(notched.sim->model());
  // The plain plate is close to uniaxial tension: u = P L / E (to 10 %).
  EXPECT_NEAR(u_plain / (P * 0.04 / 200.0e9), 1.0, 0.1);
  EXPECT_GT(u_notched, 3.0 * u_plain) << "the two-row ligament carries the whole load";
  for (auto c : notched.sim->model().points) ASSERT_TRUE(std::isfinite(notched.sim->model().fields.ux[c]));

  // Dynamics with damage: the left and right edges pulled apart.
  Ran pulled = run(rectangle(40, 20, dx, 3.0, iso,
                             notch + "[damage]\ntype = \"critical_stretch\"\n"
                                     "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\n"
                                     "velocity = [-2.0, 0.0]\ncomponents = [\"x\"]\n"
                                     "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\n"
                                     "velocity = [2.0, 0.0]\ncomponents = [\"x\"]\n"
                                     "[solver]\ntype = \"velocity_verlet\"\nsteps = 1500\n[output]\nframes = false\n"));
  ASSERT_EQ(pulled.code, 0);
  Model& m = pulled.sim->model();
  const auto phi = m.damage_index();
  double worst = 0.0;
  Vec2 where{};
  for (auto c : m.points) {
    if (m.grid.kind(c) == PointKind::Material && phi[c] > worst) worst = phi[c], where = m.grid.position(c);
  }
  ASSERT_GT(worst, 0.4) << "the ligament must break";
  EXPECT_GT(where.y, 0.018 - 3.0e-3) << where.x << ", " << where.y;
  EXPECT_GT(where.x, 0.016 - 3.0e-3);
  EXPECT_LT(where.x, 0.024 + 3.0e-3);
}

}  // namespace
}  // namespace pdsim::test
