// Dynamic runs with osb_cubic's harmonics setting (issue 20, theory.md §3.2):
// - the copper notch (share/scenes/examples/cu_notch.toml, coarse) runs
//   through fracture: a crack starts at the notch root and runs into the
//   plate, and no field is NaN;
// - alpha-Fe and Si need no harmonics, so "auto" is the paper's form: a
//   short run with damage is bitwise the same as with "off".
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

const std::string kCuNotch = "share/scenes/examples/cu_notch.toml";

// The example at dx = 100 um, m = 3 (50 x 150 points), 24 ns steps for 18 us.
const std::vector<std::string> kCoarse = {"lattice.spacing=1.0e-4", "lattice.horizon_factor=3.0",
                                          "solver.dt=2.4e-8",       "solver.steps=750",
                                          "output.frames=false",    "output.picture=false"};

// The scene's no-fail strips are two horizons wide at its own lattice
// (delta = 0.15 mm); at the coarse one (delta = 0.3 mm) they are widened to
// two horizons again, or bonds next to the driven edges break spuriously
// (theory.md §8).
InProcessRun run_scene(const std::string& scene, std::vector<std::string> overrides) {
  std::string text = read_text(source_path(scene));
  for (std::size_t at = text.find("width = 3.0e-4"); at != std::string::npos; at = text.find("width = 3.0e-4", at)) {
    text.replace(at, 14, "width = 6.0e-4");
  }
  return run_in_process(text, overrides, 1);
}

TEST(CopperNotch, CracksFromTheNotchWithoutNaN) {
  const InProcessRun r = run_scene(kCuNotch, kCoarse);
  ASSERT_EQ(r.code, 0);
  const Model& m = r.model();
  bool harmonics = false;
  for (const auto& [k, v] : m.figures) harmonics = harmonics || (k == "harmonics_K" && v == 2.0);
  EXPECT_TRUE(harmonics) << "copper runs with cos(8 psi)";
  for (auto c : m.points) {
    ASSERT_TRUE(std::isfinite(m.fields.ux[c]) && std::isfinite(m.fields.uy[c])) << "point " << c;
  }
  ASSERT_TRUE(r.crack().initiated);
  // The notch (a 1 mm square on the left edge at mid-height) has its root
  // face at x = -1.5 mm; the crack runs from there into the plate: its tip
  // is at least 1 mm right of the root, within a 30 deg cone about the
  // notch axis (from the root face's ends, +-0.5 mm).  A mode-I crack in an
  // anisotropic crystal may incline towards its easy directions (it does
  // here, by about 16 deg), but it cannot turn back or jump to the edges.
  const Vec2 root = m.body.cutouts().front().shape->root();
  const double run = r.crack().tip_x - root.x;
  EXPECT_GT(run, 1.0e-3);
  EXPECT_LT(std::abs(r.crack().tip_y - root.y), 0.5e-3 + run * std::tan(30.0 * std::numbers::pi / 180.0));
  EXPECT_GT(r.crack().length, 1.0e-3);
  // Every cracked point is in the band of the notch: nothing breaks at the
  // driven edges.
  const auto phi = m.damage_index();
  for (auto c : m.points) {
    if (phi[c] >= 0.4) {
      EXPECT_LT(std::abs(m.grid.position(c).y), 2.5e-3) << "point " << c;
    }
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// s51's notched scene, coarse, 450 steps (7.2 us: the crack starts near
// 4.3 us), with Si and Fe.
TEST(PaperCrystals, AutoIsBitwiseThePaperForm) {
  const std::vector<std::string> fe = {"material.C11=231.4e9", "material.C12=134.7e9", "material.C44=116.4e9",
                                       "material.density=7870.0"};
  for (bool iron : {false, true}) {
    std::vector<std::string> o = {"lattice.spacing=1.0e-4", "lattice.horizon_factor=3.0", "solver.dt=1.6e-8",
                                  "solver.steps=450",       "output.frames=false",        "output.picture=false"};
    if (iron) o.insert(o.end(), fe.begin(), fe.end());
    std::vector<std::string> off = o, autom = o;
    off.push_back("material.harmonics=off");
    autom.push_back("material.harmonics=auto");
    const InProcessRun a = run_scene("share/scenes/paper/s51_si_notch.toml", autom);
    const InProcessRun b = run_scene("share/scenes/paper/s51_si_notch.toml", off);
    ASSERT_EQ(a.code, 0);
    ASSERT_EQ(b.code, 0);
    EXPECT_TRUE(same_bits(a.model().fields.ux, b.model().fields.ux)) << (iron ? "Fe" : "Si");
    EXPECT_TRUE(same_bits(a.model().fields.uy, b.model().fields.uy)) << (iron ? "Fe" : "Si");
    EXPECT_TRUE(same_bits(a.model().damage_index(), b.model().damage_index())) << (iron ? "Fe" : "Si");
    EXPECT_EQ(a.crack().broken_bonds, b.crack().broken_bonds);
    EXPECT_GT(a.crack().broken_bonds, 0u) << "the comparison includes damage";
  }
}

}  // namespace
}  // namespace pdsim::test
