// Regression tests of the notched single crystal (issue 6, paper section
// 5.1, scene s51): a coarse, half-size copy of share/scenes/paper/
// s51_si_notch.toml (2.5 x 7.5 mm silicon plate, semicircular notch of
// radius 0.5 mm on the left edge at mid-height, dx = 0.1 mm, m = 3, so
// 1836 points) pulled at +-1 m/s.  Each test asserts physics, not numbers
// the code once printed:
// - the crack starts at the notch root, the stress concentration of a
//   semicircular edge notch under tension normal to its axis;
// - the mode-I crack runs across the plate, within a cone about the
//   horizontal line through the root;
// - the same inputs give bitwise the same run;
// - orientations 30 and 60 deg are mirror images about the notch axis
//   (b(psi) is even with period 90 deg, and the lattice is mirror
//   symmetric), so they crack at the same time on mirrored paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "pdsim/run/simulation.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

constexpr double kDx = 1.0e-4;
constexpr double kHorizon = 3.0 * kDx;        // delta = m dx, m = 3
constexpr double kDt = 1.6e-8;                // 0.78 of the stable step (20.5 ns)
constexpr double kRootX = -1.25e-3 + 0.5e-3;  // deepest point of the notch
constexpr double kRightEdge = 1.25e-3;

std::string notched_crystal(double orientation_deg, long steps) {
  return "[scene]\nplane = \"stress\"\nthickness = 1.0e-4\n"
         "[lattice]\nspacing = 1.0e-4\nhorizon_factor = 3.0\n"
         "[body]\nshape = \"rectangle\"\nmin = [-1.25e-3, -3.75e-3]\nmax = [1.25e-3, 3.75e-3]\n"
         "[[body.cutout]]\nname = \"notch\"\nshape = \"semicircle\"\ncenter = [-1.25e-3, 0.0]\n"
         "size = 0.5e-3\nopening = \"+x\"\n"
         "[material]\ntype = \"osb_cubic\"\nC11 = 165.6e9\nC12 = 63.9e9\nC44 = 79.5e9\n"
         "density = 2330.0\nfracture_toughness = 2.0e6\norientation_deg = " +
         std::to_string(orientation_deg) +
         "\n"
         "[corrections]\nsurface = \"energy\"\n"  // as the paper's scene
         "[damage]\ntype = \"critical_stretch\"\n"
         "[[damage.no_fail]]\nside = \"top\"\nwidth = 3.0e-4\n"
         "[[damage.no_fail]]\nside = \"bottom\"\nwidth = 3.0e-4\n"
         "[[boundary]]\nname = \"top\"\ntype = \"velocity\"\nside = \"top\"\nvelocity = [0.0, 1.0]\n"
         "components = [\"y\"]\nlayers = 3\n"
         "[[boundary]]\nname = \"bottom\"\ntype = \"velocity\"\nside = \"bottom\"\nvelocity = [0.0, -1.0]\n"
         "components = [\"y\"]\nlayers = 3\n"
         "[solver]\ntype = \"velocity_verlet\"\ndt = 1.6e-8\nsteps = " +
         std::to_string(steps) +
         "\n"
         "[output]\nframes = false\npicture = false\nenergy_every = 1\n";
}

using Finished = InProcessRun;

Finished run_crystal(double orientation_deg, long steps, int threads = 1) {
  return run_in_process(notched_crystal(orientation_deg, steps), {}, threads);
}

// 400 steps (6.4 us): the crack starts near 1.8 us and reaches the right
// edge well before the end.  Shared by the tests that need the whole run.
const Finished& full_run_0deg() {
  static const Finished f = run_crystal(0.0, 400);
  return f;
}

bool material(const Model& m, std::ptrdiff_t c) {
  return m.grid.kind(c) == PointKind::Material;
}

// Every bond broken by the time the crack initiates lies within two
// horizons of the notch root.  A point's damage is non-zero as soon as one
// bond of its family breaks, so the damaged points reach at most one
// horizon beyond the broken bonds; the cracked zone at initiation reaches
// about one more horizon (the non-local process zone).  Nothing may break
// at the driven edges (no-fail strips) or at the mouth of the notch, where
// the hoop stress is low.
TEST(S51Notch, CrackInitiatesAtTheNotchRoot) {
  const Finished& full = full_run_0deg();
  ASSERT_EQ(full.code, 0);
  ASSERT_TRUE(full.crack().initiated);
  const double t_init = full.crack().initiation_time;
  // The crack needs the stress wave from the edges (3.75 mm at ~8 km/s,
  // about 0.45 us) before it can start.
  EXPECT_GT(t_init, 0.45e-6);
  const long step_init = std::lround(t_init / kDt);

  const Finished at_init = run_crystal(0.0, step_init);
  ASSERT_EQ(at_init.code, 0);
  const Model& m = at_init.model();
  ASSERT_EQ(m.body.cutouts().size(), 1u);
  const Vec2 root = m.body.cutouts().front().shape->root();
  EXPECT_NEAR(root.x, kRootX, 1e-12);
  EXPECT_NEAR(root.y, 0.0, 1e-12);
  // The truncated run reaches the same initiation at its last step.
  EXPECT_TRUE(at_init.crack().initiated);
  EXPECT_EQ(at_init.crack().initiation_time, t_init);

  const auto phi = m.damage_index();
  int damaged = 0;
  double farthest = 0.0;
  for (auto c : m.points) {
    if (!material(m, c) || phi[c] <= 0.0) continue;
    ++damaged;
    farthest = std::max(farthest, norm(m.grid.position(c) - root));
  }
  EXPECT_GT(damaged, 0);
  EXPECT_LE(farthest, 2.0 * kHorizon + kDx) << "damage at initiation reaches " << farthest << " m from the notch root";
}

// At 0 deg the problem is symmetric about the notch axis and the crack is
// mode I: it runs across the plate, perpendicular to the pull.  Dynamic
// branching and the crystal's anisotropy may tilt its branches, but a
// crack that turned more than 30 deg towards a driven edge would be wrong.
// So every cracked point outside the notch's initial zone lies in the cone
// |y| <= tan(30 deg) (x - x_root) + delta, and the crack crosses at least
// 80 % of the ligament (else the band would be met trivially).
TEST(S51Notch, CrackPathStaysInABandAboutTheNotchAxis) {
  const Finished& full = full_run_0deg();
  ASSERT_EQ(full.code, 0);
  const Model& m = full.model();
  const double dx = m.grid.dx();
  ASSERT_DOUBLE_EQ(dx, kDx);
  const auto phi = m.damage_index();
  const double threshold = 0.4;                          // theory.md §10: cracked at damage >= 0.4
  const double slope = std::tan(std::acos(-1.0) / 6.0);  // tan 30 deg
  int cracked = 0, outside = 0;
  double reach = -1e9, worst = -1e9;
  for (auto c : m.points) {
    if (!material(m, c) || phi[c] < threshold) continue;
    const Vec2 p = m.grid.position(c);
    if (m.body.distance_to_cutouts(p) <= dx * (1.0 + 1e-9)) continue;  // the initial zone
    ++cracked;
    reach = std::max(reach, p.x);
    const double excess = std::abs(p.y) - (slope * (p.x - kRootX) + kHorizon);
    worst = std::max(worst, excess);
    if (excess > 0.0) ++outside;
  }
  ASSERT_GT(cracked, 0);
  EXPECT_EQ(outside, 0) << "cracked points outside the band; worst by " << worst << " m";
  EXPECT_GE(reach - kRootX, 0.8 * (kRightEdge - kRootX));
  // The tracker's own crack length agrees: it spans the ligament.
  EXPECT_GE(full.crack().length, 0.8 * (kRightEdge - kRootX));
}

// Same inputs, same run, to the last bit: displacements, velocities and
// damage.  (Thread counts are KernelPaths' business; one thread here keeps
// the test cheap on a loaded machine.)
TEST(S51Notch, SameInputsGiveBitwiseIdenticalRuns) {
  const long steps = 140;  // past initiation: bonds are breaking
  const Finished a = run_crystal(0.0, steps);
  const Finished b = run_crystal(0.0, steps);
  ASSERT_EQ(a.code, 0);
  ASSERT_EQ(b.code, 0);
  ASSERT_GT(a.crack().broken_bonds, 0u);
  const Model& ma = a.model();
  const Model& mb = b.model();
  ASSERT_EQ(ma.points, mb.points);
  EXPECT_TRUE(ma.fields.ux == mb.fields.ux);
  EXPECT_TRUE(ma.fields.uy == mb.fields.uy);
  EXPECT_TRUE(ma.fields.vx == mb.fields.vx);
  EXPECT_TRUE(ma.fields.vy == mb.fields.vy);
  EXPECT_TRUE(ma.damage_index() == mb.damage_index());
  EXPECT_EQ(a.crack().broken_bonds, b.crack().broken_bonds);
  EXPECT_EQ(a.crack().initiation_time, b.crack().initiation_time);
}

// 60 deg is the mirror image of 30 deg about the notch axis: under y -> -y
// a bond at phi goes to -phi, and b(-phi - 60) = b(phi + 60) = b(phi - 30)
// (b is even and has period 90 deg).  The lattice is mirror symmetric, so
// the two runs crack at the same sampled time, break the same number of
// bonds (to 1 %, for rounding in the order of summation), and their damage
// fields mirror each other except at a few points.
TEST(S51Notch, ThirtyAndSixtyDegreesAreMirrorImages) {
  const long steps = 250;
  const Finished a = run_crystal(30.0, steps);
  const Finished b = run_crystal(60.0, steps);
  ASSERT_EQ(a.code, 0);
  ASSERT_EQ(b.code, 0);
  ASSERT_TRUE(a.crack().initiated);
  ASSERT_TRUE(b.crack().initiated);
  EXPECT_NEAR(a.crack().initiation_time, b.crack().initiation_time, 1.5 * kDt);
  const double na = static_cast<double>(a.crack().broken_bonds), nb = static_cast<double>(b.crack().broken_bonds);
  ASSERT_GT(na, 0.0);
  EXPECT_NEAR(na, nb, 0.01 * na);
  const Model& m = a.model();
  const auto pa = a.model().damage_index(), pb = b.model().damage_index();
  const int ny = m.grid.ny();
  int compared = 0, differing = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < m.grid.nx(); ++i) {
      const auto c = m.grid.index(i, j), cm = m.grid.index(i, ny - 1 - j);
      if (!m.grid.exists(c) || !material(m, c)) continue;
      ASSERT_TRUE(m.grid.exists(cm) && material(m, cm));
      ++compared;
      if (std::abs(pa[c] - pb[cm]) > 0.05) ++differing;
    }
  }
  ASSERT_GT(compared, 1000);
  EXPECT_LE(differing, compared / 100) << differing << " of " << compared << " points break the mirror symmetry";
  // And the crack really is tilted off the axis (else the test says little).
  EXPECT_GT(std::abs(a.crack().tip_y), kDx);
  EXPECT_LT(a.crack().tip_y * b.crack().tip_y, 0.0);
}

}  // namespace
}  // namespace pdsim::test
