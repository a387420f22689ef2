// Regression tests of dynamic fracture in polycrystals (issue 6, paper
// sections 4.3 and 5.2), on a coarse copy of the s43 scene
// (share/scenes/paper/s43_fe_poly_dynamic.toml: 5 x 5 mm of alpha-Fe, two
// 0.4 mm edge pre-cracks on the centre line, the left and right edges
// pulled apart at +-15 m/s, 0.3 mm no-fail strips), made coarse by
// overrides: 40 x 40 points (dx = 0.125 mm), m = 3, 16 Voronoi grains in
// [-45, 45] deg, dt = 10 ns (a quarter of the stable step, 40 ns at this dx
// and m).  A grain holds about 100 points, more than a horizon (pi m^2 = 28;
// theory.md §9).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

constexpr double kDx = 1.25e-4;
constexpr double kHorizon = 3.0 * kDx;
constexpr double kTipY = 2.1e-3;  // the pre-cracks run from y = +-2.5 mm to +-2.1 mm along x = 0
constexpr double kDt = 1.0e-8;

const std::string& s43_text() {
  static const std::string text = read_text(source_path("share/scenes/paper/s43_fe_poly_dynamic.toml"));
  return text;
}

std::vector<std::string> coarse(long steps, const std::vector<std::string>& more) {
  std::vector<std::string> o{"lattice.spacing=1.25e-4",
                             "lattice.horizon_factor=3.0",
                             "microstructure.grains=16",
                             "solver.dt=1.0e-8",
                             "solver.steps=" + std::to_string(steps),
                             "output.frames=false",
                             "output.picture=false"};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

using Ran = InProcessRun;

Ran run(long steps, const std::vector<std::string>& overrides = {}, int threads = 1) {
  const int previous = omp_get_max_threads();  // the run sets the OpenMP count
  Ran r = run_in_process(s43_text(), coarse(steps, overrides), threads);
  omp_set_num_threads(previous);
  return r;
}

// A crack starts at the tips of the pre-cracks, nowhere else.  Under the
// pull, the stress waves from the two driven edges stretch the plate by
// about 2 v / c = 2 * 15 / 4100 = 0.007 where they meet on the centre line,
// below the smallest critical stretch of a grain here (0.012 at psi = 45 deg,
// delta = 0.375 mm; theory.md §12 scaled by delta^-1/2).  So only the stress
// concentration at a tip breaks bonds.  At the first step with a cracked
// point outside the initial damage zone, every such point must lie within
// one horizon plus two spacings of a tip (the damage index of a point
// reaches 0.4 only once the bonds of a whole horizon around it break).
TEST(PolycrystalFracture, CrackInitiatesAtThePreCrackTips) {
  const long steps = 300;  // 3 us, the paper's duration
  Ran full = run(steps);
  ASSERT_EQ(full.code, 0);
  const CrackSummary& c = full.sim->summary().crack;
  ASSERT_TRUE(c.initiated) << "the plate must crack within 3 us";
  EXPECT_GT(c.initiation_time, 0.0);
  // The cracks run from the tips towards the centre: more than a quarter
  // of the 4.2 mm between the tips by 3 us.
  EXPECT_GT(c.length, 0.25 * 2.0 * kTipY);

  const long first = std::lround(c.initiation_time / kDt);
  Ran at_start = run(0);
  Ran at_initiation = run(first);
  ASSERT_EQ(at_start.code, 0);
  ASSERT_EQ(at_initiation.code, 0);
  const Model& m0 = at_start.sim->model();
  const Model& m1 = at_initiation.sim->model();
  ASSERT_EQ(m0.grid.cells(), m1.grid.cells());
  const auto phi0 = m0.damage_index();
  const auto phi1 = m1.damage_index();
  std::size_t fresh = 0;
  double farthest = 0.0;
  for (auto cell : m1.points) {
    if (m1.grid.kind(cell) != PointKind::Material || phi1[cell] < 0.4 || phi0[cell] >= 0.4) continue;
    const Vec2 p = m1.grid.position(cell);
    const double to_tip = std::min(std::hypot(p.x, p.y - kTipY), std::hypot(p.x, p.y + kTipY));
    farthest = std::max(farthest, to_tip);
    ++fresh;
  }
  EXPECT_GT(fresh, 0u) << "the step of initiation has a newly cracked point";
  EXPECT_LE(farthest, kHorizon + 2.0 * kDx) << "a crack started away from the pre-crack tips";
}

// GBC scales the critical stretch of the bonds between two grains (theory.md §6,
// eq. 29).  At GBC 0.5 boundaries break at half the stretch of the grains
// beside them, so the crack runs mostly along them: most broken bonds join
// two grains.  At GBC 2 boundaries are twice as strong and the crack cuts
// through the grains: most broken bonds lie inside one grain.  The share
// of bonds that join two grains in the intact plate (about 20 % for 16
// grains at m = 3) is the neutral value a crack blind to the boundaries
// would show: GBC 0.5 must break boundary bonds above it, GBC 2 below it.
TEST(PolycrystalFracture, IntergranularShareIsHigherAtGbcHalfThanAtGbcTwo) {
  Ran weak = run(300, {"microstructure.grain_boundary_coefficient=0.5"});
  Ran strong = run(300, {"microstructure.grain_boundary_coefficient=2.0"});
  ASSERT_EQ(weak.code, 0);
  ASSERT_EQ(strong.code, 0);
  const CrackSummary& w = weak.sim->summary().crack;
  const CrackSummary& s = strong.sim->summary().crack;
  ASSERT_GT(w.broken_bonds, 100u) << "the plate must break at GBC 0.5";
  ASSERT_GT(s.broken_bonds, 100u) << "the plate must break at GBC 2";

  // The neutral share: bonds between two grains among all bonds.
  const Model& m = strong.sim->model();
  std::size_t all = 0, across = 0;
  for (auto k : m.points) {
    if (m.grid.kind(k) != PointKind::Material) continue;
    for (int o = 0; o < m.bonds.stencil.size(); ++o) {
      const auto j = k + m.bonds.stencil.lin[o];
      if (m.grid.kind(j) != PointKind::Material) continue;
      ++all;
      if (m.grain_of(k) != m.grain_of(j)) ++across;
    }
  }
  ASSERT_GT(all, 0u);
  const double neutral = static_cast<double>(across) / static_cast<double>(all);
  EXPECT_GT(neutral, 0.02);
  EXPECT_LT(neutral, 0.5);

  EXPECT_GT(w.intergranular_fraction, s.intergranular_fraction);
  EXPECT_GT(w.intergranular_fraction, 0.5) << "GBC 0.5: intergranular fracture dominates";
  EXPECT_LT(s.intergranular_fraction, 0.5) << "GBC 2: transgranular fracture dominates";
  EXPECT_GT(w.intergranular_fraction, neutral) << "GBC 0.5: boundaries break more often than their share";
  EXPECT_LT(s.intergranular_fraction, neutral) << "GBC 2: boundaries break less often than their share";
}

// The share result on one microstructure could be luck of the seed (the
// audit of docs/results/dynamic/): it must hold on each seed of a small
// ensemble, three Voronoi microstructures of 16 grains.
TEST(PolycrystalFracture, IntergranularShareIsHigherAtGbcHalfOnEverySeed) {
  for (const int seed : {1, 2, 3}) {
    const std::string s = "microstructure.seed=" + std::to_string(seed);
    Ran weak = run(300, {"microstructure.grain_boundary_coefficient=0.5", s});
    Ran strong = run(300, {"microstructure.grain_boundary_coefficient=2.0", s});
    ASSERT_EQ(weak.code, 0) << s;
    ASSERT_EQ(strong.code, 0) << s;
    ASSERT_GT(weak.crack().broken_bonds, 100u) << s;
    ASSERT_GT(strong.crack().broken_bonds, 100u) << s;
    EXPECT_GT(weak.crack().intergranular_fraction, strong.crack().intergranular_fraction) << s;
  }
}

// The audit's complaint: after the two edge cracks link, the old average
// speed (length at the end over time since initiation) read 1743 m/s at
// 2 us and 992 m/s at 3 us for one plate.  speed_before_link_up ends at the sample
// before link-up (theory.md §10), so two runs of the same plate that stop at
// different times after the link-up give bitwise the same speed and link-up
// time.  The samples are fixed (energy_every = 2) so that both runs see the
// same ones.  At GBC 1 the two cracks grow from the tips and meet near the
// centre within 3 us (at GBC 0.5 the crack from one tip runs along
// boundaries to the opposite edge instead, and nothing links).
TEST(PolycrystalFracture, SpeedBeforeLinkUpDoesNotDependOnWhenTheRunStops) {
  const std::vector<std::string> sampled{"microstructure.grain_boundary_coefficient=1.0", "output.energy_every=2"};
  Ran shorter = run(300, sampled);
  Ran longer = run(400, sampled);
  const CrackSummary& a = shorter.crack();
  const CrackSummary& b = longer.crack();
  ASSERT_TRUE(a.initiated);
  ASSERT_GE(a.link_up_time, 0.0) << "the two edge cracks must link within 3 us at GBC 1";
  EXPECT_GT(a.link_up_time, a.initiation_time);
  EXPECT_EQ(a.link_up_time, b.link_up_time);
  EXPECT_EQ(a.speed_before_link_up, b.speed_before_link_up);
  EXPECT_GT(a.speed_before_link_up, 0.0);
  // Below the shear-wave speed sqrt(C44 / rho) = 3846 m/s of the crystal:
  // a crack's speed, not the jump of joining.
  EXPECT_LT(a.speed_before_link_up, 3846.0);
  // The lengths do differ: the crack goes on growing after link-up.
  EXPECT_GE(b.length, a.length);
}

// The same seed gives the same grains, orientations and crack, bit for bit,
// on one thread or two (the model's blocks make results independent of the
// thread count); another seed gives another microstructure, so the check is
// not vacuous.
TEST(PolycrystalFracture, SameSeedGivesIdenticalResults) {
  const long steps = 200;  // past initiation (about 1.7 us here)
  Ran a = run(steps, {}, 1);
  Ran b = run(steps, {}, 2);
  Ran other = run(0, {"microstructure.seed=2"});
  ASSERT_EQ(a.code, 0);
  ASSERT_EQ(b.code, 0);
  ASSERT_EQ(other.code, 0);
  const Model& ma = a.sim->model();
  const Model& mb = b.sim->model();
  EXPECT_EQ(ma.grain, mb.grain);
  EXPECT_EQ(ma.orientation_deg, mb.orientation_deg);
  EXPECT_NE(ma.grain, other.sim->model().grain);
  EXPECT_NE(ma.orientation_deg, other.sim->model().orientation_deg);
  EXPECT_EQ(ma.fields.ux, mb.fields.ux);
  EXPECT_EQ(ma.fields.uy, mb.fields.uy);
  EXPECT_EQ(ma.damage_index(), mb.damage_index());
  const CrackSummary& ca = a.sim->summary().crack;
  const CrackSummary& cb = b.sim->summary().crack;
  EXPECT_TRUE(ca.initiated);
  EXPECT_EQ(ca.initiation_time, cb.initiation_time);
  EXPECT_EQ(ca.length, cb.length);
  EXPECT_EQ(ca.broken_bonds, cb.broken_bonds);
  EXPECT_EQ(ca.intergranular_fraction, cb.intergranular_fraction);
}

}  // namespace
}  // namespace pdsim::test
