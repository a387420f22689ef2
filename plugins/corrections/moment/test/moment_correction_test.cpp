// The moment-matching correction (theory.md §5.2) against independent
// solutions: CalculiX on the s41 plate, the built-in FEM on the s42
// polycrystal, the uniform-strain solution of a plate on rollers; the
// positive definiteness of the corrected operator; energy conservation and
// the stable step in dynamics.  The bounds are the issue's: the independent
// linearised reference reaches 0.31-0.34 % on s41 at 200 x 100, m = 6,
// 0.61 % at 100 x 50, m = 4, 0.99 % on s42 and 0.32 % on the rollers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "pdsim/compare/compare_run.hpp"
#include "pdsim/compare/field_error.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/util/eigen.hpp"
#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

const std::string kS41 = "share/scenes/paper/s41_fe_single_static.toml";
const std::string kS42 = "share/scenes/paper/s42_fe_poly_static.toml";

// ---------------------------------------------------------------------------
// s41 against CalculiX (CPS8, 200 x 100 elements, nodal values every 0.2 um).
// The bounds of the moment correction hold at the PD points, where the
// built-in FEM comparison measures too; at the CalculiX nodes the PD field
// is extrapolated half a cell beyond its outer rows, which adds about
// 0.15 % at 0 deg to either correction (0.40 -> 0.56 % with the energy
// method).

struct S41Case {
  double gamma_deg;
  const char* csv;
  std::string surface;
  double spacing, m;
  double lo, hi;  // the relative L2 error must lie in [lo, hi)
};

std::string s41_name(const ::testing::TestParamInfo<S41Case>& info) {
  const S41Case& c = info.param;
  return c.surface + "_gamma" + std::to_string(static_cast<int>(c.gamma_deg)) + "_m" +
         std::to_string(static_cast<int>(c.m));
}

class S41Moment : public ::testing::TestWithParam<S41Case> {};

TEST_P(S41Moment, AgainstCalculix) {
  const S41Case& c = GetParam();
  StaticRun r =
      run_static(kS41, {"material.orientation_deg=" + format_real(c.gamma_deg), "solver.type=cg_static",
                        "solver.tolerance=1e-10", "corrections.surface=" + c.surface,
                        "lattice.spacing=" + format_real(c.spacing), "lattice.horizon_factor=" + format_real(c.m)});
  const PointReference ref = read_reference_csv(source_path(std::string("tests/data/calculix/") + c.csv));
  // At the PD points (CalculiX interpolated on its 0.2 um grid), and at the
  // CalculiX nodes (PD interpolated, extrapolated half a cell to the edges).
  const FieldError at_pd = compare_at_model_points(r.sim->model(), ref);
  const FieldError at_nodes = compare_with_points(r.sim->model(), ref);
  EXPECT_EQ(at_pd.skipped, 0u);
  std::printf(
      "[ moment   ] s41 %s, gamma %g deg, m = %g, dx = %g: PD against CalculiX %.4f %% at the PD points, "
      "%.4f %% at the CalculiX nodes\n",
      c.surface.c_str(), c.gamma_deg, c.m, c.spacing, 100.0 * at_pd.rel_l2, 100.0 * at_nodes.rel_l2);
  EXPECT_GE(at_nodes.rel_l2, c.lo);
  EXPECT_LT(c.surface == "moment" ? at_pd.rel_l2 : at_nodes.rel_l2, c.hi);
}

INSTANTIATE_TEST_SUITE_P(
    S41, S41Moment,
    ::testing::Values(S41Case{0.0, "fe_single_crystal_g0.csv", "moment", 1e-7, 6.0, 0.0, 0.005},
                      S41Case{30.0, "fe_single_crystal_g30.csv", "moment", 1e-7, 6.0, 0.0, 0.005},
                      S41Case{30.0, "fe_single_crystal_g30.csv", "moment", 2e-7, 4.0, 0.0, 0.01},
                      // The paper's energy method is unchanged: 1.220 % at the CalculiX nodes before the
                      // moment correction existed (docs/results/static/s41_calculix.txt).
                      S41Case{30.0, "fe_single_crystal_g30.csv", "energy", 1e-7, 6.0, 0.0121, 0.0123}),
    s41_name);

// ---------------------------------------------------------------------------
// s42 (20 grains, 240 x 120, m = 6) against the built-in FEM on the same
// grain map (which matches an independent CalculiX model to 0.005 %).
TEST(S42Moment, AgainstBuiltInFem) {
  const CompareOutcome out = compare_in_process(
      kS42, {"solver.type=cg_static", "solver.tolerance=1e-10", "corrections.surface=moment"}, "s42-moment");
  ASSERT_TRUE(out.compared);
  std::printf("[ moment   ] s42 240 x 120, m = 6: PD against the built-in FEM %.4f %%\n",
              100.0 * out.report.field.rel_l2);
  EXPECT_LT(out.report.field.rel_l2, 0.012);
}

// ---------------------------------------------------------------------------
// A plate on rollers (left edge: ux = 0, one point held in y) under uniform
// traction: the exact solution is the uniform strain eps_xx = P/E,
// eps_yy = -nu P/E.  200 x 100, m = 6.  Next to the loaded column the field
// is off by a few per cent: the traction enters as a body force on one
// column (theory.md §8), which no surface correction changes; the pointwise
// maximum is reported.
std::string rollers_scene(const std::string& solver) {
  return R"(
[scene]
plane = "stress"
thickness = 1.0e-3
[lattice]
spacing = 1.0e-3
horizon_factor = 6.0
[body]
shape = "rectangle"
min = [0.0, -0.05]
max = [0.2, 0.05]
[material]
type = "osb_isotropic"
youngs_modulus = 200e9
poisson_ratio = 0.3
density = 7800.0
[corrections]
surface = "moment"
[[boundary]]
name = "roller"
type = "fixed"
side = "left"
components = ["x"]
[[boundary]]
name = "pin"
type = "fixed"
region = { min = [0.0, -0.0006], max = [0.001, 0.0006] }
components = ["y"]
[[boundary]]
name = "pull"
type = "traction"
side = "right"
traction = [100.0e6, 0.0]
[solver]
)" + solver;
}

class Rollers : public ::testing::TestWithParam<std::string> {};

TEST_P(Rollers, UniformStrainWithinHalfAPercent) {
  const bool adr = GetParam() == "adr";
  InProcessRun r = run_in_process(rollers_scene(adr ? "type = \"adr\"\ntolerance = 1e-9\nmax_iterations = 200000\n"
                                                    : "type = \"cg_static\"\ntolerance = 1e-10\n"),
                                  {}, 0);
  ASSERT_EQ(r.code, 0);
  const Model& m = r.model();
  const double P = 100e6, E = 200e9, nu = 0.3;
  ErrorSum sum;
  double worst = 0.0;
  Vec2 worst_at{};
  double umax = 0.0;
  for (auto c : m.points) {
    if (m.grid.kind(c) != PointKind::Material) continue;
    const Vec2 x = m.grid.position(c);
    const Vec2 exact{P / E * x.x, -nu * P / E * x.y};
    sum.add({m.fields.ux[c], m.fields.uy[c]}, exact);
    umax = std::max(umax, std::hypot(exact.x, exact.y));
  }
  for (auto c : m.points) {
    if (m.grid.kind(c) != PointKind::Material) continue;
    const Vec2 x = m.grid.position(c);
    const double d = std::hypot(m.fields.ux[c] - P / E * x.x, m.fields.uy[c] + nu * P / E * x.y) / umax;
    if (d > worst) {
      worst = d;
      worst_at = x;
    }
  }
  const double err = sum.result().rel_l2;
  std::printf("[ moment   ] rollers %s: relative L2 %.4f %%, pointwise max %.3f %% of max |u| at (%g, %g)\n",
              GetParam().c_str(), 100.0 * err, 100.0 * worst, worst_at.x, worst_at.y);
  EXPECT_LT(err, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Solvers, Rollers, ::testing::Values("cg_static", "adr"),
                         [](const auto& info) { return info.param; });

// ---------------------------------------------------------------------------
// Positive definiteness: the smallest eigenvalue of the corrected linear
// operator K (free components) is positive.  Lanczos with full
// reorthogonalisation: a negative eigenvalue sits at the isolated low end of
// the spectrum, where Ritz values converge first, and Ritz values never go
// below the smallest eigenvalue, so a negative one would show.
double smallest_ritz_value(Model& m, int steps) {
  const std::size_t cells = m.grid.cells();
  std::vector<std::ptrdiff_t> dof_cell;
  std::vector<int> dof_comp;
  for (auto c : m.points) {
    if (!(m.constrained[c] & kConstrainX)) dof_cell.push_back(c), dof_comp.push_back(0);
    if (!(m.constrained[c] & kConstrainY)) dof_cell.push_back(c), dof_comp.push_back(1);
  }
  const std::size_t n = dof_cell.size();
  std::vector<double> ux(cells, 0.0), uy(cells, 0.0), fx(cells), fy(cells);
  auto apply = [&](const Eigen::VectorXd& v) {
    std::fill(ux.begin(), ux.end(), 0.0);
    std::fill(uy.begin(), uy.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) (dof_comp[i] ? uy : ux)[dof_cell[i]] = v[i];
    m.linear_force(ux.data(), uy.data(), fx.data(), fy.data());
    Eigen::VectorXd out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = -(dof_comp[i] ? fy : fx)[dof_cell[i]];
    return out;
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::MatrixXd Q(n, steps + 1);
  Eigen::VectorXd q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = uni(rng);
  Q.col(0) = q.normalized();
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(steps, steps);
  int k = 0;
  for (; k < steps; ++k) {
    Eigen::VectorXd w = apply(Q.col(k));
    for (int pass = 0; pass < 2; ++pass) {  // full reorthogonalisation, twice
      for (int j = 0; j <= k; ++j) {
        const double h = Q.col(j).dot(w);
        if (pass == 0 && j == k) T(k, k) = h;
        w -= h * Q.col(j);
      }
    }
    const double b = w.norm();
    if (k + 1 < steps) {
      T(k, k + 1) = T(k + 1, k) = b;
      Q.col(k + 1) = w / b;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(T.topLeftCorner(k, k));
  return es.eigenvalues()(0) / es.eigenvalues()(k - 1);  // relative to the largest
}

struct DefiniteCase {
  std::string name, scene;
  std::vector<std::string> overrides;
};

class MomentDefinite : public ::testing::TestWithParam<DefiniteCase> {};

TEST_P(MomentDefinite, SmallestEigenvaluePositive) {
  const DefiniteCase& c = GetParam();
  std::vector<std::string> o = c.overrides;
  o.push_back("corrections.surface=moment");
  const Scene scene = load_scene(source_path(c.scene), o, plugins());
  auto m = Model::build(scene, plugins(), {});
  const double lmin = smallest_ritz_value(*m, 150);
  std::printf("[ moment   ] %s: smallest Ritz value / largest %.3e, %zu fallback points\n", c.name.c_str(), lmin,
              m->correction_fallback_points);
  EXPECT_GT(lmin, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MomentDefinite,
                         ::testing::Values(DefiniteCase{"s41_gamma30", kS41, {"material.orientation_deg=30"}},
                                           // Copper (A = 3.21) with the cubic harmonic cos(8 psi) (theory.md §3.2).
                                           DefiniteCase{"s41_copper_gamma30",
                                                        kS41,
                                                        {"material.orientation_deg=30", "material.C11=168.4e9",
                                                         "material.C12=121.4e9", "material.C44=75.4e9",
                                                         "material.density=8960.0"}},
                                           DefiniteCase{"s42", kS42, {}},
                                           DefiniteCase{"s51_square_notch", "share/scenes/paper/s51_si_notch.toml", {}},
                                           DefiniteCase{"hole_and_precrack", "share/scenes/examples/shapes.toml", {}}),
                         [](const auto& info) { return info.param.name; });

// ---------------------------------------------------------------------------
// Dynamics with the correction: a velocity-driven rotated Fe crystal keeps
// |kinetic + strain - external work| within 1 % of the work, and the
// default step (0.8 of the reported stable one) and 0.95 of it stay bounded
// for 20,000 steps (the corrected stiffness is in the stable-step estimate).
std::string pulled_fe(const std::string& solver) {
  return R"(
[scene]
thickness = 1.0e-3
[lattice]
spacing = 1.0e-3
horizon_factor = 3.0
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [0.040, 0.020]
[material]
type = "osb_cubic"
C11 = 231.4e9
C12 = 134.7e9
C44 = 116.4e9
density = 7870.0
orientation_deg = 30.0
[corrections]
surface = "moment"
[[boundary]]
name = "left"
type = "velocity"
side = "left"
velocity = [-1.0, 0.0]
[[boundary]]
name = "right"
type = "velocity"
side = "right"
velocity = [1.0, 0.0]
[solver]
type = "velocity_verlet"
)" + solver +
         "[output]\nframes = false\nenergy_every = 5\n";
}

TEST(MomentDynamics, EnergyIsBalanced) {
  InProcessRun r = run_in_process(pulled_fe("steps = 600\n"), {}, 1);
  ASSERT_EQ(r.code, 0);
  const auto& rows = r.sim->energy_rows();
  double worst = 0.0, wmax = 0.0;
  for (const auto& row : rows) wmax = std::max(wmax, std::abs(row.external_work));
  ASSERT_GT(wmax, 0.0);
  for (const auto& row : rows) {
    if (row.external_work < 1e-3 * wmax) continue;
    worst = std::max(worst, std::abs(row.kinetic + row.strain - row.external_work) / row.external_work);
  }
  EXPECT_LT(worst, 0.01);
}

TEST(MomentDynamics, StableFor20000StepsAtPointNineFive) {
  InProcessRun probe = run_in_process(pulled_fe("steps = 1\n"), {}, 1);
  const double stable = probe.summary().dt_stable;
  ASSERT_GT(stable, 0.0);
  InProcessRun def = run_in_process(pulled_fe("steps = 20000\n"), {}, 1);
  EXPECT_EQ(def.code, 0);
  InProcessRun r = run_in_process(pulled_fe("steps = 20000\ndt = " + format_real(0.95 * stable) + "\n"), {}, 1);
  EXPECT_EQ(r.code, 0);
}

}  // namespace
}  // namespace pdsim::test
