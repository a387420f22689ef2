// Coarse versions of the static studies of share/studies/ (issue "Static
// validation and speed against error"), on the paper's scenes as the files
// stand:
// - s41's m-convergence at a fixed horizon, through `pdsim study` in compare
//   mode (the error against the built-in FEM must fall as m grows);
// - `--set solver.type=cg_static|adr` (with tolerance and max_iterations)
//   and `--set material.type=bb_cubic` are accepted on s41 and s42, and the
//   two static solvers reach the same state;
// - s41's PD field against the CalculiX data of tests/data/calculix/ at
//   0 and 30 deg on a coarse lattice (PDSIM_FULL_S41=1: at the paper's
//   200 x 100, m = 6, with the issue's 1 % and 2 % bounds).
// Bounds come from docs/theory.md and from the solvers' tolerances, not from
// outputs of the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/compare/field_error.hpp"
#include "pdsim/run/simulation.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

const std::string kS41 = "share/scenes/paper/s41_fe_single_static.toml";
const std::string kS42 = "share/scenes/paper/s42_fe_poly_static.toml";

// ---------------------------------------------------------------------------
// m-convergence at a fixed horizon delta = m dx = 1 um (paper Fig. 4a), as a
// study of three cases: 40 x 20 points at m = 2, 60 x 30 at m = 3 and
// 80 x 40 at m = 4.  At a fixed horizon the nonlocal solution is fixed, and
// only the quadrature of the family integrals improves with m, so the
// distance to the local (FEM) solution must fall.  The FEM is Q8 on the
// lattice cells; its own discretisation error is far below the PD error
// even at 40 x 20 (a 240 x 120 mesh, reference.refine = 6, moves the m = 2
// error from 26.54 % to 26.52 %), so the comparison sees the PD side.
TEST(StaticStudies, S41ErrorFallsAsMGrowsAtFixedHorizon) {
  ScratchDir dir("static-m-convergence");
  write_text(dir / "m.toml", R"([study]
name = "coarse s41 m-convergence"
scene = ")" + source_path(kS41) + R"("
mode = "compare"
[set]
"solver.type" = "cg_static"
"solver.tolerance" = 1.0e-8
"output.frames" = false
[[zip]]
"lattice.spacing" = [5.0e-7, 3.3333333333333335e-7, 2.5e-7]
"lattice.horizon_factor" = [2, 3, 4]
)");
  const CommandResult r =
      run_pdsim({"study", (dir / "m.toml").string(), "--out", (dir / "out").string(), "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(dir / "out" / "cases")) cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());  // 001_..., 002_..., 003_...: m = 2, 3, 4
  ASSERT_EQ(cases.size(), 3u);
  const int nx[] = {40, 60, 80};
  std::vector<double> err;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto j = nlohmann::json::parse(read_text(cases[i] / "compare.json"));
    EXPECT_EQ(j.at("points").get<int>(), nx[i] * nx[i] / 2) << cases[i];
    EXPECT_TRUE(j.at("converged").get<bool>()) << cases[i];
    err.push_back(j.at("field_rel_l2").get<double>());
    std::printf("[ static   ] s41, delta = 1 um, m = %zu: relative L2 against FEM %.3e\n", i + 2, err.back());
  }
  EXPECT_LT(err[1], err[0]);
  EXPECT_LT(err[2], err[1]);
  // theory.md §5 measures 2.6 % at 100 x 50, m = 4 (delta = 0.8 um); 80 x 40 at
  // m = 4 is a slightly coarser lattice with a larger horizon: below 5 %.
  EXPECT_LT(err[2], 0.05);
  EXPECT_CONTAINS(read_text(dir / "out" / "report.md"), "error_vs_lattice.horizon_factor");
}

// ---------------------------------------------------------------------------
// The habit of switching solver and model on the paper's scenes: `pdsim
// check` accepts the overrides as the scene files stand.

struct Switch {
  std::string name;
  std::vector<std::string> sets;
  std::string expect;  // in the resolved scene pdsim check prints
};

TEST(StaticStudies, PaperScenesTakeSolverAndModelSwitches) {
  const std::vector<Switch> switches = {
      {"cg", {"solver.type=cg_static", "solver.tolerance=1e-6", "solver.max_iterations=5000"}, "type = 'cg_static'"},
      {"adr", {"solver.type=adr", "solver.tolerance=1e-6", "solver.max_iterations=5000"}, "type = 'adr'"},
      {"bb", {"material.type=bb_cubic"}, "type = 'bb_cubic'"},
      {"bb_cg", {"material.type=bb_cubic", "solver.type=cg_static"}, "type = 'cg_static'"},
  };
  for (const std::string& scene : {kS41, kS42}) {
    for (const auto& s : switches) {
      std::vector<std::string> args = {"check", source_path(scene)};
      for (const auto& v : s.sets) args.insert(args.end(), {"--set", v});
      const CommandResult r = run_pdsim(args);
      EXPECT_EQ(r.exit_code, 0) << scene << " " << s.name << "\n" << r.output;
      EXPECT_CONTAINS(r.output, s.expect);
      if (s.name == "cg" || s.name == "adr") {
        EXPECT_CONTAINS(r.output, "max_iterations = 5000");
      }
    }
  }
}

// Both static solvers on the paper scenes (coarse lattices), switched by
// overrides only: they must reach the same state.  ADR relaxes the full
// (geometrically nonlinear) bond forces, CG solves the linearised operator
// (theory.md §7), so the two states differ at first order in the strain, about
// P / E(0) = 150 MPa / 132.3 GPa = 1.1e-3 here (E(0) from theory.md §12), with
// an order-one factor: below 10 P / E(0).  That the difference is the
// nonlinearity and nothing else (a different linear solution, a loose
// stop) shows in its scaling: at a tenth of the load it must fall about
// tenfold; below a fifth allows for the residual.  Both solvers stop at a
// relative residual of 1e-10, whose share is far smaller (cond(K) <= 1e4 on
// these 20 x 10 and 40 x 20 lattices).

double relative_difference(Model& a, Model& b) {
  ErrorSum sum;
  for (auto c : a.points) {
    if (a.grid.kind(c) == PointKind::Material)
      sum.add({a.fields.ux[c], a.fields.uy[c]}, {b.fields.ux[c], b.fields.uy[c]});
  }
  return sum.result().rel_l2;
}

TEST(StaticStudies, AdrAndCgReachTheSameStateOnThePaperScenes) {
  struct Coarse {
    std::string scene;
    std::vector<std::string> lattice;
  };
  const std::vector<Coarse> scenes = {
      {kS41, {"lattice.spacing=1e-6", "lattice.horizon_factor=3"}},
      // 40 x 20 points: 40 per grain, more than a horizon's pi m^2 = 28.
      {kS42, {"lattice.spacing=1.25e-4", "lattice.horizon_factor=3"}},
  };
  constexpr double kStrain = 150.0e6 / 1.322790e11;
  for (const auto& c : scenes) {
    for (const std::string material : {"osb_cubic", "bb_cubic"}) {
      double d[2] = {0.0, 0.0};
      for (int load = 0; load < 2; ++load) {
        auto with = [&](const std::string& solver) {
          std::vector<std::string> o = c.lattice;
          o.insert(o.end(), {"solver.type=" + solver, "solver.tolerance=1e-10", "solver.max_iterations=200000",
                             "material.type=" + material});
          if (load == 1) o.emplace_back("boundary.pull.traction=[15.0e6, 0.0]");
          return o;
        };
        StaticRun adr = run_static(c.scene, with("adr"));
        StaticRun cg = run_static(c.scene, with("cg_static"));
        EXPECT_EQ(adr.sim->summary().solver, "adr");
        EXPECT_EQ(cg.sim->summary().solver, "cg_static");
        d[load] = relative_difference(adr.sim->model(), cg.sim->model());
        // CG needs far fewer iterations than ADR (theory.md §7).
        EXPECT_LT(cg.sim->summary().iterations, adr.sim->summary().iterations) << c.scene << " " << material;
        std::printf("[ static   ] %s %s, %s load: adr %ld its, cg %ld its, relative difference %.1e\n",
                    fs::path(c.scene).stem().c_str(), material.c_str(), load == 0 ? "full" : "a tenth of the",
                    adr.sim->summary().iterations, cg.sim->summary().iterations, d[load]);
      }
      EXPECT_LT(d[0], 10.0 * kStrain) << c.scene << " " << material;
      EXPECT_LT(d[1], 0.2 * d[0]) << c.scene << " " << material;
    }
  }
}

// ---------------------------------------------------------------------------
// s41 PD against CalculiX (reference/fem/, CPS8 on 200 x 100 elements), the
// PD field interpolated bilinearly at the 101 x 51 CalculiX nodes.
// Coarse: 100 x 50 points, m = 4, where theory.md §5 measures 2.6 % at 0 deg;
// 30 deg is allowed twice the 0 deg level, as the issue's full-resolution
// bounds (1 % and 2 %) do.  PDSIM_FULL_S41=1 runs the paper's 200 x 100,
// m = 6 with those bounds (several seconds: not for every CI run).

struct CalculixCase {
  double gamma_deg;
  const char* csv;
  double coarse_bound, full_bound;
};
void PrintTo(const CalculixCase& c, std::ostream* os) {
  *os << "gamma " << c.gamma_deg << " deg, " << c.csv;
}

class S41AgainstCalculix : public ::testing::TestWithParam<CalculixCase> {};

TEST_P(S41AgainstCalculix, FieldError) {
  const auto& c = GetParam();
  const char* full_env = std::getenv("PDSIM_FULL_S41");
  const bool full = full_env != nullptr && std::string(full_env) == "1";
  std::vector<std::string> o = {"material.orientation_deg=" + std::to_string(c.gamma_deg), "solver.type=cg_static",
                                "solver.tolerance=1e-8"};
  if (!full) o.insert(o.end(), {"lattice.spacing=2e-7", "lattice.horizon_factor=4"});
  StaticRun r = run_static(kS41, o);
  const PointReference ref = read_reference_csv(source_path(std::string("tests/data/calculix/") + c.csv));
  const FieldError e = compare_with_points(r.sim->model(), ref);
  EXPECT_EQ(e.points, ref.points.size());
  EXPECT_EQ(e.skipped, 0u);
  EXPECT_LT(e.rel_l2, full ? c.full_bound : c.coarse_bound) << "gamma " << c.gamma_deg;
  std::printf("[ static   ] s41 %s, gamma %g deg: PD against CalculiX, relative L2 %.3e (%zu points, %ld CG its)\n",
              full ? "200 x 100, m = 6" : "100 x 50, m = 4", c.gamma_deg, e.rel_l2, e.points,
              r.sim->summary().iterations);
}

INSTANTIATE_TEST_SUITE_P(S41, S41AgainstCalculix,
                         ::testing::Values(CalculixCase{0.0, "fe_single_crystal_g0.csv", 0.03, 0.01},
                                           CalculixCase{30.0, "fe_single_crystal_g30.csv", 0.06, 0.02}),
                         [](const auto& info) {
                           return "gamma" + std::to_string(static_cast<int>(info.param.gamma_deg));
                         });

}  // namespace
}  // namespace pdsim::test
