// Regression tests of the crack metrics of theory.md §10 (framework/src/run/
// crack_tracker.cpp) where a crack does not start at the point the length
// is measured from:
// - a square edge notch cracks at its two re-entrant corners, half a side
//   from the root (the middle of its inner face).  The crack is connected
//   to the notch from its first step, so its length must be > 0 from the
//   step of initiation on, about the corner's distance from the root; an
//   average speed divided by a delay until the crack reached the root would
//   be no speed;
// - a pre-cracked plate cracks at the tip of the pre-crack.  The points
//   beside the pre-crack's faces start with damage just under 0.4 (the
//   bonds that cross the pre-crack are broken from t = 0), so the theory.md §10
//   initial damage zone must take in the points within dx of the pre-crack
//   (a pre-crack is a notch of zero width) or a few bonds breaking beside
//   it would count as initiation; and the length at initiation is that of
//   the new crack, not the 0.4 mm of the pre-crack.  The initiation time is
//   a property of the plate, so two lattices at the same horizon must give
//   it to within 10 %.
// The tests compute the initial zone themselves (cracked at t = 0, or
// within dx of the notch or pre-crack) and assert where the cracked points
// are, not numbers the code once printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "pdsim/run/simulation.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

constexpr double kThreshold = 0.4;  // theory.md §10: cracked at damage >= 0.4

using Ran = InProcessRun;

Ran run_text(const std::string& text, const std::vector<std::string>& overrides) {
  return run_in_process(text, overrides, 1);
}

// Cracked points at the end of `now` that lie outside the initial zone of
// theory.md §10: not cracked in `start` (the same scene at t = 0) and farther
// than dx from the notch (distance_to_cutouts) or from the pre-crack
// (`from_precrack`, the test's own geometry).
template <class Distance>
std::vector<Vec2> cracked_outside_zone(const Model& start, const Model& now, Distance from_precrack) {
  const double dx = now.grid.dx();
  const auto phi0 = start.damage_index();
  const auto phi = now.damage_index();
  std::vector<Vec2> out;
  for (auto c : now.points) {
    if (now.grid.kind(c) != PointKind::Material || phi[c] < kThreshold || phi0[c] >= kThreshold) continue;
    const Vec2 p = now.grid.position(c);
    if (now.body.distance_to_cutouts(p) <= dx * (1.0 + 1e-9) || from_precrack(p) <= dx * (1.0 + 1e-9)) continue;
    out.push_back(p);
  }
  return out;
}

// --- Square notch ---------------------------------------------------------
// The s51 scene (share/scenes/paper/s51_si_notch.toml) made half-size and
// coarse by overrides, as s51_notch_test.cpp does: a 2.5 x 7.5 mm silicon
// plate, dx = 0.1 mm, m = 3, pulled at +-1 m/s, with a square notch of
// side 0.6 mm on the left edge at mid-height, at 0 deg: root (-0.65, 0) mm,
// inner corners (-0.65, +-0.3) mm.
constexpr double kSide = 0.6e-3;
constexpr double kSqDx = 1.0e-4;
constexpr double kSqHorizon = 3.0 * kSqDx;
constexpr double kSqDt = 1.6e-8;
const Vec2 kSqRoot{-1.25e-3 + kSide, 0.0};

Ran run_square(long steps) {
  static const std::string text = read_text(source_path("share/scenes/paper/s51_si_notch.toml"));
  return run_text(
      text,
      {"lattice.spacing=1.0e-4", "lattice.horizon_factor=3.0", "body.min=[-1.25e-3, -3.75e-3]",
       "body.max=[1.25e-3, 3.75e-3]", "body.cutout.notch.shape=square", "body.cutout.notch.center=[-1.25e-3, 0.0]",
       "body.cutout.notch.size=0.6e-3", "material.orientation_deg=0.0", "boundary.top.velocity=[0.0, 1.0]",
       "boundary.bottom.velocity=[0.0, -1.0]", "solver.dt=1.6e-8", "solver.steps=" + std::to_string(steps),
       "output.frames=false", "output.picture=false", "output.energy_every=1"});
}

// The crack starts at the corners, not at the root, and the tracker's
// length is > 0 from the step of initiation on: at that step it is the
// distance from the root to the cracked points by a corner, half a side
// give or take the process zone (a horizon and two spacings).
TEST(CrackMetrics, CrackFromASquareNotchCornerHasLengthFromItsFirstStep) {
  // 160 steps (2.6 us): past initiation (about 1.7 us), before the crack
  // crosses the plate.
  const Ran full = run_square(160);
  ASSERT_EQ(full.code, 0);
  ASSERT_TRUE(full.crack().initiated);
  const double t_init = full.crack().initiation_time;
  const long first = std::lround(t_init / kSqDt);
  ASSERT_GT(first, 0);
  ASSERT_LT(first, 160);

  const Ran start = run_square(0);
  const Ran at_init = run_square(first);
  ASSERT_EQ(start.code, 0);
  ASSERT_EQ(at_init.code, 0);
  ASSERT_EQ(at_init.crack().initiation_time, t_init);
  const Vec2 root = at_init.model().body.cutouts().front().shape->root();
  ASSERT_NEAR(norm(root - kSqRoot), 0.0, 1e-12);

  const auto fresh = cracked_outside_zone(start.model(), at_init.model(), [](Vec2) { return 1.0; });
  ASSERT_FALSE(fresh.empty());
  for (const Vec2& p : fresh) {
    const double to_corner = std::min(norm(p - Vec2{kSqRoot.x, 0.5 * kSide}), norm(p - Vec2{kSqRoot.x, -0.5 * kSide}));
    EXPECT_LE(to_corner, kSqHorizon + 2.0 * kSqDx)
        << "a crack started at (" << p.x << ", " << p.y << "), not at a corner";
    EXPECT_LT(to_corner, norm(p - root)) << "nearer the root than a corner";
  }
  // Length from the first step on: > 0 and about the corner's distance.
  EXPECT_GT(at_init.crack().length, 0.0);
  EXPECT_NEAR(at_init.crack().length, 0.5 * kSide, kSqHorizon + 2.0 * kSqDx);
  // And it grows from there (the full run's length is the crack's reach).
  EXPECT_GT(full.crack().length, at_init.crack().length);
}

// --- Pre-cracked plate ----------------------------------------------------
// A 2.5 x 2.5 mm alpha-Fe single crystal (0 deg) with one 0.4 mm edge
// pre-crack from the middle of the top edge, the left and right edges
// pulled apart at +-15 m/s as in s43, horizon 0.3 mm, dt = 10 ns.
// Lattices: dx = 62.5 um (m = 4.8) and 50 um (m = 6).
constexpr double kPlateHorizon = 3.0e-4;
constexpr double kMouthY = 1.25e-3;
constexpr double kTipY = 0.85e-3;
constexpr double kPlateDt = 1.0e-8;

const std::string& plate_text() {
  static const std::string text =
      "[scene]\nplane = \"stress\"\nthickness = 1.0e-4\n"
      "[lattice]\nspacing = 6.25e-5\nhorizon_factor = 4.8\n"
      "[body]\nshape = \"rectangle\"\nmin = [-1.25e-3, -1.25e-3]\nmax = [1.25e-3, 1.25e-3]\n"
      "[[crack]]\nname = \"top\"\nfrom = [0.0, 1.25e-3]\nto = [0.0, 0.85e-3]\n"
      "[material]\ntype = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\n"
      "density = 7870.0\nfracture_toughness = 58.4e6\norientation_deg = 0.0\n"
      "[damage]\ntype = \"critical_stretch\"\n"
      "[[damage.no_fail]]\nside = \"left\"\nwidth = 3.0e-4\n"
      "[[damage.no_fail]]\nside = \"right\"\nwidth = 3.0e-4\n"
      "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-15.0, 0.0]\n"
      "components = [\"x\"]\nlayers = 3\n"
      "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [15.0, 0.0]\n"
      "components = [\"x\"]\nlayers = 3\n"
      "[solver]\ntype = \"velocity_verlet\"\ndt = 1.0e-8\nsteps = 10\n"
      "[output]\nframes = false\npicture = false\nenergy_every = 1\n";
  return text;
}

Ran run_plate(long steps, const std::vector<std::string>& more = {}) {
  std::vector<std::string> o{"solver.steps=" + std::to_string(steps)};
  o.insert(o.end(), more.begin(), more.end());
  return run_text(plate_text(), o);
}

// 130 steps (1.3 us): the stress waves from the two edges meet at the
// centre line after about 0.3 us; the tip cracks near 1.1 us.
const Ran& plate_coarse() {
  static const Ran r = run_plate(130);
  return r;
}

double from_precrack(Vec2 p) {
  const double y = std::clamp(p.y, kTipY, kMouthY);
  return std::hypot(p.x, p.y - y);
}

// At the step of initiation every cracked point outside the initial zone
// lies ahead of the tip (below it, towards the plate's centre) and within a
// horizon and two spacings of it, far from the mouth; the crack length is
// > 0 and under a horizon (the process zone), not the pre-crack's 0.4 mm.
TEST(CrackMetrics, PreCrackedPlateInitiatesAtTheTipNotTheMouth) {
  const Ran& full = plate_coarse();
  ASSERT_EQ(full.code, 0);
  ASSERT_TRUE(full.crack().initiated);
  const double dx = full.model().grid.dx();
  ASSERT_DOUBLE_EQ(dx, 6.25e-5);
  const long first = std::lround(full.crack().initiation_time / kPlateDt);
  ASSERT_GT(first, 30) << "nothing can break before the waves reach the pre-crack";

  const Ran start = run_plate(0);
  const Ran at_init = run_plate(first);
  ASSERT_EQ(start.code, 0);
  ASSERT_EQ(at_init.code, 0);
  ASSERT_EQ(at_init.crack().initiation_time, full.crack().initiation_time);

  // The points beside the pre-crack start damaged (the bonds across it are
  // broken) but below the threshold nowhere near 1: the zone matters.
  const auto phi0 = start.model().damage_index();
  double beside = 0.0;
  for (auto c : start.model().points) {
    const Vec2 p = start.model().grid.position(c);
    if (from_precrack(p) <= dx) beside = std::max(beside, phi0[c]);
  }
  EXPECT_GT(beside, 0.3);

  const auto fresh = cracked_outside_zone(start.model(), at_init.model(), from_precrack);
  ASSERT_FALSE(fresh.empty());
  for (const Vec2& p : fresh) {
    const double to_tip = std::hypot(p.x, p.y - kTipY);
    EXPECT_LE(p.y, kTipY) << "a crack started beside the pre-crack at (" << p.x << ", " << p.y << ")";
    EXPECT_LE(to_tip, kPlateHorizon + 2.0 * dx)
        << "a crack started away from the tip at (" << p.x << ", " << p.y << ")";
    EXPECT_GT(kMouthY - p.y, 0.5 * (kMouthY - kTipY)) << "a crack started at the mouth";
  }
  // The new crack is one process zone long, under a horizon (the
  // pre-crack's points counted would make it 0.37 mm, mouth to tip), and
  // its farthest point is ahead of the tip.
  EXPECT_GT(at_init.crack().length, 0.0);
  EXPECT_LT(at_init.crack().length, kPlateHorizon);
  EXPECT_LE(at_init.crack().tip_y, kTipY);
}

// The same plate at dx = 50 um, m = 6 (the same horizon): the initiation
// time is the plate's, to 10 % (the coarser lattice is m = 4.8, where the
// s51 convergence check found about 5 % per step of m).
TEST(CrackMetrics, PreCrackedPlateInitiationTimeIsTheSameAtTwoLattices) {
  const Ran& coarse = plate_coarse();
  const Ran fine = run_plate(130, {"lattice.spacing=5.0e-5", "lattice.horizon_factor=6.0"});
  ASSERT_EQ(coarse.code, 0);
  ASSERT_EQ(fine.code, 0);
  ASSERT_TRUE(coarse.crack().initiated);
  ASSERT_TRUE(fine.crack().initiated);
  const double a = coarse.crack().initiation_time, b = fine.crack().initiation_time;
  EXPECT_NEAR(a, b, 0.1 * 0.5 * (a + b)) << "initiation at " << a << " s (dx 62.5 um) and " << b << " s (dx 50 um)";
  EXPECT_GT(fine.crack().length, 0.0);
}

// The metrics do not depend on how often the tracker samples (issue 18,
// item 6: initiation 2.43 / 2.70 / 5.40 us and speed 2700 / 2943 / 0 m/s for
// 100 / 2000 / 20000 steps).  Sampled every 100 steps instead of every
// step, the plate's initiation is found on the same step, and a crack that
// grew has a speed, never 0.
TEST(CrackMetrics, InitiationIsFoundOnItsStepWhateverTheSampling) {
  const Ran& every = plate_coarse();
  const Ran sparse = run_plate(130, {"output.energy_every=100"});
  ASSERT_EQ(sparse.code, 0);
  ASSERT_TRUE(every.crack().initiated);
  ASSERT_TRUE(sparse.crack().initiated);
  EXPECT_EQ(sparse.crack().initiation_time, every.crack().initiation_time);
  EXPECT_EQ(sparse.crack().length, every.crack().length);
  ASSERT_GT(sparse.crack().length, 0.0);
  EXPECT_GT(sparse.crack().average_speed, 0.0);
  // Within one sample of the finest: the same end, the same initiation.
  EXPECT_NEAR(sparse.crack().average_speed, every.crack().average_speed, 1e-9 * every.crack().average_speed);
}

}  // namespace
}  // namespace pdsim::test
