// `pdsim compare` end to end on a coarse s41 plate (issue "Static validation
// and speed against error"): the files it writes and the numbers in
// compare.json, against facts that do not come from the code under test
// (the CalculiX tip displacement, node and dof counts of the mesh).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/output/vtk_io.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// The s41 plate (20 x 10 um, alpha-Fe, clamped left, 150 MPa right) on a
// 40 x 20 lattice with m = 3 and a loose ADR tolerance: a few seconds.
std::vector<std::string> coarse_s41(const std::string& out) {
  return {"compare", source_path("share/scenes/paper/s41_fe_single_static.toml"),
          "--set",   "lattice.spacing=5e-7",
          "--set",   "lattice.horizon_factor=3",
          "--set",   "solver.tolerance=1e-5",
          "--out",   out,
          "--quiet", "--threads",
          "1"};
}

nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(read_text(p));
}

TEST(CompareCommand, CoarsePlateEndToEnd) {
  ScratchDir dir("compare-coarse");
  const auto r = run_pdsim(coarse_s41(dir.path().string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "pdsim: compare:");

  const auto j = read_json(dir / "compare.json");
  for (const char* key : {"scene", "pd_solver", "reference", "points", "bonds", "iterations", "converged", "dofs",
                          "field_rel_l2", "max_abs_error", "reference_max_displacement", "pd_wall_seconds",
                          "reference_wall_seconds", "probes", "reference_figures"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["pd_solver"], "adr");
  EXPECT_EQ(j["reference"], "fem");
  EXPECT_EQ(j["points"], 40 * 20);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_GT(j["iterations"].get<long>(), 0);
  // Q8 on 40 x 20 elements: 81 x 41 lattice nodes less the 40 x 20 element
  // centres; the clamp fixes both components of the 41 nodes of x = -10 um.
  EXPECT_EQ(j["reference_figures"]["nodes"].get<double>(), 81.0 * 41.0 - 40.0 * 20.0);
  EXPECT_EQ(j["dofs"], 2 * (81 * 41 - 40 * 20) - 2 * 41);
  // The largest displacement is the tip's: CalculiX ux(10 um, 0) = 22.418 nm
  // (theory.md §12) on 200 x 100 elements; the lattice centres sit dx/2 inside, so
  // allow 1 %.
  EXPECT_NEAR(j["reference_max_displacement"].get<double>(), 22.418e-9, 0.01 * 22.418e-9);
  // A coarse PD model with m = 3 is not the paper's 0.4 %, but it is the
  // same solution: a few per cent (theory.md §5 quotes 2.6 % at 100 x 50, m = 4).
  const double err = j["field_rel_l2"].get<double>();
  EXPECT_GT(err, 0.0);
  EXPECT_LT(err, 0.10);
  EXPECT_LE(j["max_abs_error"].get<double>(), j["reference_max_displacement"].get<double>());
  EXPECT_GT(j["pd_wall_seconds"].get<double>(), 0.0);
  EXPECT_GT(j["reference_wall_seconds"].get<double>(), 0.0);
  for (const char* probe : {"centre_y0", "centre_x0"}) {
    ASSERT_TRUE(j["probes"].contains(probe)) << probe;
    EXPECT_GT(j["probes"][probe]["samples"].get<int>(), 90) << probe;
  }
  // ux along y = 0 is the main signal; its error is of the field's order.
  EXPECT_LT(j["probes"]["centre_y0"]["ux_rel_l2"].get<double>(), 0.10);

  // The reference as a VTK series: fem/<stem>.pvd lists one frame.
  const auto pvd = dir / "fem" / "s41_fe_single_static.pvd";
  ASSERT_TRUE(std::filesystem::exists(pvd));
  EXPECT_CONTAINS(read_text(pvd), "s41_fe_single_static_000000.vtu");
  const PointCloud nodes = read_vtu(dir / "fem" / "s41_fe_single_static_000000.vtu");
  EXPECT_EQ(nodes.positions.size(), 81u * 41u - 40u * 20u);
  bool found = false;
  for (const auto& a : nodes.arrays) {
    if (a.name != "displacement") continue;
    found = true;
    EXPECT_EQ(a.components, 3);
    EXPECT_EQ(a.values.size(), 3 * nodes.positions.size());
  }
  EXPECT_TRUE(found);

  // error.png and the usual PD outputs.
  const std::string png = read_text(dir / "error.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  for (const char* f : {"summary.json", "resolved.toml", "s41_fe_single_static.pvd", "probes/centre_y0.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  // The default reference was added to the resolved scene.
  EXPECT_CONTAINS(read_text(dir / "resolved.toml"), "[reference]");
}

// A nonlinear static solver (adr) is said to include geometric
// nonlinearity, in compare.json and as a warning; --linear solves the
// linearised problem (cg_static), which differs from the adr state at first
// order in the strain (P / E(0) ~ 1.1e-3 on s41, theory.md §7) and is
// therefore not the same field.
TEST(CompareCommand, NonlinearSolverIsNamedAndLinearCompares) {
  ScratchDir dir("compare-linear");
  const auto adr = run_pdsim(coarse_s41((dir / "adr").string()));
  ASSERT_EQ(adr.exit_code, 0) << adr.output;
  EXPECT_CONTAINS(adr.output, "geometric nonlinearity");
  const auto ja = read_json(dir / "adr" / "compare.json");
  EXPECT_EQ(ja["pd_solver"], "adr");
  EXPECT_TRUE(ja["pd_geometric_nonlinearity"].get<bool>());
  EXPECT_CONTAINS(ja["note"].get<std::string>(), "--linear");

  auto args = coarse_s41((dir / "linear").string());
  args.push_back("--linear");
  const auto lin = run_pdsim(args);
  ASSERT_EQ(lin.exit_code, 0) << lin.output;
  EXPECT_EQ(lin.output.find("geometric nonlinearity"), std::string::npos) << lin.output;
  const auto jl = read_json(dir / "linear" / "compare.json");
  EXPECT_EQ(jl["pd_solver"], "cg_static");
  EXPECT_FALSE(jl["pd_geometric_nonlinearity"].get<bool>());
  EXPECT_FALSE(jl.contains("note"));
  EXPECT_NE(ja["field_rel_l2"].get<double>(), jl["field_rel_l2"].get<double>());
}

TEST(CompareCommand, ReferenceKeysFromTheCommandLine) {
  ScratchDir dir("compare-q4");
  auto args = coarse_s41(dir.path().string());
  for (const char* s : {"reference.type=fem", "reference.order=1", "solver.tolerance=1e-3"}) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_pdsim(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = read_json(dir / "compare.json");
  // Q4: 41 x 21 nodes, 21 of them clamped.
  EXPECT_EQ(j["dofs"], 2 * 41 * 21 - 2 * 21);
  EXPECT_EQ(j["reference_figures"]["nodes_per_element"].get<double>(), 4.0);
}

TEST(CompareCommand, RefusesDynamicSolvers) {
  ScratchDir dir("compare-dynamic");
  auto args = coarse_s41(dir.path().string());
  args.insert(args.end(), {"--set", "solver.type=velocity_verlet", "--set", "solver.steps=10"});
  // velocity_verlet has no tolerance key: drop that override.
  for (std::size_t k = 0; k + 1 < args.size(); ++k) {
    if (args[k + 1] == "solver.tolerance=1e-5")
      args.erase(args.begin() + static_cast<long>(k), args.begin() + static_cast<long>(k) + 2);
  }
  const auto r = run_pdsim(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "static");
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));  // refused before running
}

TEST(CompareCommand, RefusesVelocityBoundaries) {
  ScratchDir dir("compare-velocity");
  // The tiny scene driven at a velocity, with a static solver.
  const std::string scene =
      edited(edited(tiny_scene(), "type = \"traction\"\nside = \"right\"\ntraction = [1.0e8, 0.0]",
                    "type = \"velocity\"\nside = \"right\"\nvelocity = [1.0, 0.0]"),
             "type = \"velocity_verlet\"\nsteps = 20", "type = \"adr\"\nmax_iterations = 10");
  write_text(dir / "velocity.toml", scene);
  const auto r = run_pdsim({"compare", (dir / "velocity.toml").string(), "--out", (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "boundary 'pull' prescribes a velocity");
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "compare.json"));
}

}  // namespace
}  // namespace pdsim::test
