// The fast-kernel promises (issue "Fast kernels"): the result does not depend
// on the thread count, the neighbour-list path computes the stencil path's
// forces, and a scene allocates only the state it needs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pdsim/run/simulation.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// A small s43-like plate: a 12-grain alpha-Fe polycrystal with an edge
// pre-crack, pulled hard enough that bonds break within the run, so the
// damage path (the fused test, the rare recording loop, the alive bits)
// and the grain-boundary segments are all exercised.
std::string cracked_polycrystal(const std::string& material, const std::string& kernel = "stencil") {
  return "[scene]\nthickness = 1.0e-4\n"
         "[lattice]\nspacing = 5.0e-5\nhorizon_factor = 3.0\nkernel = \"" +
         kernel +
         "\"\n"
         "[body]\nshape = \"rectangle\"\nmin = [-1.25e-3, -1.25e-3]\nmax = [1.25e-3, 1.25e-3]\n"
         "[[crack]]\nfrom = [0.0, 1.25e-3]\nto = [0.0, 0.75e-3]\n"
         "[material]\ntype = \"" +
         material +
         "\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\n"
         "density = 7870.0\nfracture_toughness = 58.4e6\n"
         "[microstructure]\ntype = \"voronoi_sobol\"\ngrains = 12\nseed = 3\n"
         "orientation_range_deg = [-45.0, 45.0]\ngrain_boundary_coefficient = 0.5\n"
         "[damage]\ntype = \"critical_stretch\"\n"
         "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-60.0, 0.0]\n"
         "components = [\"x\"]\n"
         "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [60.0, 0.0]\n"
         "components = [\"x\"]\n"
         "[solver]\ntype = \"velocity_verlet\"\ndt = 5.0e-9\nsteps = 120\n"
         "[output]\nframes = false\npicture = false\n";
}

using Finished = InProcessRun;

Finished run_with_threads(const std::string& text, int threads) {
  Finished f = run_in_process(text, {}, threads);
  EXPECT_EQ(f.code, 0);
  return f;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// Every point sums its own bonds in a fixed order, whatever thread owns it,
// so 1, 2 and 3 threads give the same bits (the thread count only changes
// which thread runs a block, never the order of additions).
TEST(KernelPaths, ThreadCountsGiveBitwiseIdenticalRuns) {
  for (const std::string material : {"osb_cubic", "bb_cubic"}) {
    SCOPED_TRACE(material);
    const std::string text = cracked_polycrystal(material);
    const Finished one = run_with_threads(text, 1);
    std::size_t broken = 0, inter = 0;
    one.sim->model().broken_bond_counts(broken, inter);
    ASSERT_GT(broken, 100u) << "the run must break bonds to exercise the damage path";
    for (int threads : {2, 3}) {
      SCOPED_TRACE(threads);
      const Finished other = run_with_threads(text, threads);
      const Fields& a = one.sim->model().fields;
      const Fields& b = other.sim->model().fields;
      EXPECT_TRUE(bitwise_equal(a.ux, b.ux));
      EXPECT_TRUE(bitwise_equal(a.uy, b.uy));
      EXPECT_TRUE(bitwise_equal(a.vx, b.vx));
      EXPECT_TRUE(bitwise_equal(a.vy, b.vy));
      std::size_t broken_b = 0, inter_b = 0;
      other.sim->model().broken_bond_counts(broken_b, inter_b);
      EXPECT_EQ(broken_b, broken);
      EXPECT_EQ(inter_b, inter);
    }
  }
}

// A smooth field with strains of 1 to 3 % (s = 2e-2), beyond the critical
// stretch in places, plus a rotation (the kernels are nonlinear in the
// rotation); s is s_left for x < 0 and s_right for x > 0.
void stretch(Model& m, double s_left, double s_right) {
  for (auto c : m.points) {
    const Vec2 x = m.grid.position(c);
    const double s = x.x > 0.0 ? s_right : s_left;
    m.fields.ux[c] = s * x.x * (1.0 + 200.0 * x.y) - 1e-2 * x.y;
    m.fields.uy[c] = 1e-6 * std::sin(2000.0 * x.x) + 1e-2 * x.x;
  }
}

// Two models broke the same bonds (in all, and between grains), at least
// `at_least` of them.
void expect_same_broken_bonds(const Model& a, const Model& b, std::size_t at_least) {
  std::size_t broken_a = 0, broken_b = 0, inter_a = 0, inter_b = 0;
  a.broken_bond_counts(broken_a, inter_a);
  b.broken_bond_counts(broken_b, inter_b);
  EXPECT_GE(broken_a, at_least);
  EXPECT_EQ(broken_a, broken_b);
  EXPECT_EQ(inter_a, inter_b);
}

// The neighbour-list path holds the same bonds with the same coefficients,
// so for one displacement field it gives the stencil path's forces up to the
// rounding of a different summation order, and breaks the same bonds.
TEST(KernelPaths, NeighbourListGivesTheStencilForces) {
  struct Case {
    std::string material;
    std::vector<std::string> set;
  };
  // The third case is cubic with 2 C44 = C11 - C12 (isotropic constants);
  // the first three take the default moment correction, the last the
  // energy method's symmetric factors.
  for (const Case& k : {Case{"osb_cubic", {}}, Case{"bb_cubic", {}}, Case{"osb_cubic", {"material.C44=48.35e9"}},
                        Case{"osb_cubic", {"corrections.surface=energy"}}}) {
    SCOPED_TRACE(k.material + (k.set.empty() ? "" : " " + k.set[0]));
    auto stencil = model_from_text(cracked_polycrystal(k.material), true, k.set);
    auto list = model_from_text(cracked_polycrystal(k.material, "neighbour_list"), true, k.set);
    ASSERT_TRUE(list->bonds.use_neighbour_list);
    ASSERT_FALSE(stencil->bonds.use_neighbour_list);
    ASSERT_EQ(stencil->bonds.bond_count, list->bonds.bond_count);
    for (Model* m : {stencil.get(), list.get()}) {
      stretch(*m, 2e-2, 2e-2);
      m->internal_force(true);
    }
    double fmax = 0.0, diff = 0.0;
    for (auto c : stencil->points) {
      fmax = std::max({fmax, std::abs(stencil->fields.fx[c]), std::abs(stencil->fields.fy[c])});
      diff = std::max({diff, std::abs(stencil->fields.fx[c] - list->fields.fx[c]),
                       std::abs(stencil->fields.fy[c] - list->fields.fy[c])});
    }
    ASSERT_GT(fmax, 0.0);
    // ~100 bonds of one point summed in another order: a few ulps of the
    // largest bond force each, well under 1e-12 of the largest net force.
    EXPECT_LT(diff, 1e-12 * fmax);
    expect_same_broken_bonds(*stencil, *list, 1);
  }
}

std::size_t pieced_points(const Model& m) {
  std::size_t n = 0;
  for (const auto& s : m.bonds.segments) n += s.pieced ? s.length : 0;
  return n;
}

// The two layouts of the shallow bonds' coefficients (pieces of a table of
// the (offset, class, class) triples, or per-bond arrays) hold the same
// values, so the forces and the broken bonds are bitwise the same; the
// pieces take less memory.  With and without bond state (the kernels tell a
// missing bond by its alive bit, or by its zero stiffness).
TEST(KernelPaths, ShallowBondLayoutsGiveBitwiseIdenticalForces) {
  struct Case {
    std::string material;
    std::vector<std::string> set;
    bool damage;
  };
  for (const Case& k : {Case{"osb_cubic", {"corrections.surface=energy"}, true}, Case{"osb_cubic", {}, true},
                        Case{"bb_cubic", {}, true}, Case{"osb_cubic", {"corrections.surface=energy"}, false},
                        Case{"bb_cubic", {"corrections.surface=energy"}, false}}) {
    SCOPED_TRACE(k.material + (k.set.empty() ? "" : " " + k.set[0]) + (k.damage ? " damage" : " no damage"));
    std::string text = cracked_polycrystal(k.material);
    if (!k.damage) {
      const std::string damage = "[damage]\ntype = \"critical_stretch\"\n";
      text.replace(text.find(damage), damage.size(), "");
      text.replace(text.find("[[crack]]"), text.find("[material]") - text.find("[[crack]]"), "");
    }
    std::vector<std::string> pieces_set = k.set, arrays_set = k.set;
    pieces_set.push_back("lattice.shallow_bonds=pieces");
    arrays_set.push_back("lattice.shallow_bonds=arrays");
    auto pieces = model_from_text(text, true, pieces_set);
    auto arrays = model_from_text(text, true, arrays_set);
    ASSERT_EQ(pieces->bonds.has_bond_state, k.damage);
    ASSERT_GT(pieced_points(*pieces), pieces->points.size() / 2);
    ASSERT_EQ(pieced_points(*arrays), 0u);
    EXPECT_LT(pieces->bonds.coef.bytes(), arrays->bonds.coef.bytes());
    for (Model* m : {pieces.get(), arrays.get()}) {
      stretch(*m, 2e-2, 2e-2);
      m->internal_force(k.damage);
    }
    EXPECT_TRUE(bitwise_equal(pieces->fields.fx, arrays->fields.fx));
    EXPECT_TRUE(bitwise_equal(pieces->fields.fy, arrays->fields.fy));
    expect_same_broken_bonds(*pieces, *arrays, k.damage ? 1 : 0);
  }
}

// The smallest critical extension of the bonds of each shallow segment with
// per-bond arrays, per offset, from the arrays themselves (existing bonds
// only); the other segments' entries are +inf.
std::vector<double> smallest_array_critical_extensions(const Model& m) {
  const BondSystem& B = m.bonds;
  const std::size_t n = static_cast<std::size_t>(B.stencil.size());
  std::vector<double> least(B.segments.size() * n, HUGE_VAL);
  const std::vector<double>& ecrit = B.coef.shallow[static_cast<int>(Channel::CriticalExtension)];
  const std::vector<double>& stiff = B.coef.shallow[static_cast<int>(Channel::Stiffness)];
  for (std::size_t q = 0; q < B.segments.size(); ++q) {
    const Segment& s = B.segments[q];
    if (s.deep || s.pieced) continue;
    for (std::size_t o = 0; o < n; ++o) {
      for (int i = 0; i < s.length; ++i) {
        const std::size_t at = s.coef + o * s.length + i;
        if (stiff[at] != 0.0) least[q * n + o] = std::min(least[q * n + o], ecrit[at]);  // a missing bond holds zeros
      }
    }
  }
  return least;
}

// A shallow segment (per-bond arrays or pieces) reads its critical
// extensions only at offsets where a bond's extension exceeds the offset's
// floor, and sums again the points whose bonds then broke; a segment near
// critical takes the exact loop.  Both give the same bits: the same forces and the same broken
// bonds, with many bonds breaking on the right half of the plate and none on
// the left.  After the evaluation the segments that met a bond beyond their
// floor are near critical, the others not.
TEST(KernelPaths, CriticalFloorLoopGivesTheExactLoopsBits) {
  for (const std::string layout : {"arrays", "pieces"}) {
    for (const std::string set : {"corrections.surface=energy", "corrections.surface=moment", ""}) {
      for (const std::string material : {"osb_cubic", "bb_cubic"}) {
        if (set.empty() && material == "osb_cubic") continue;
        SCOPED_TRACE(material + " " + set + " " + layout);
        std::vector<std::string> sets{"lattice.shallow_bonds=" + layout};
        if (!set.empty()) sets.push_back(set);
        auto floor = model_from_text(cracked_polycrystal(material), true, sets);
        auto exact = model_from_text(cracked_polycrystal(material), true, sets);
        ASSERT_FALSE(floor->bonds.coef.critical_floor.empty());
        // The floor is the smallest critical extension of the arrays' bonds.
        if (layout == "arrays") {
          EXPECT_EQ(floor->bonds.coef.critical_floor, smallest_array_critical_extensions(*floor));
        } else {
          ASSERT_GT(pieced_points(*floor), floor->points.size() / 2);
        }
        // Every segment of the second model near critical: the exact loop.
        std::fill(exact->bonds.near_critical.begin(), exact->bonds.near_critical.end(), std::uint8_t{255});
        for (Model* m : {floor.get(), exact.get()}) {
          stretch(*m, 1e-6, 2e-2);  // nearly no strain on the left
          m->internal_force(true);
        }
        EXPECT_TRUE(bitwise_equal(floor->fields.fx, exact->fields.fx));
        EXPECT_TRUE(bitwise_equal(floor->fields.fy, exact->fields.fy));
        expect_same_broken_bonds(*floor, *exact, 500);
        EXPECT_TRUE(floor->bonds.alive == exact->bonds.alive);
        const auto& near = floor->bonds.near_critical;
        EXPECT_GT(std::count(near.begin(), near.end(), std::uint8_t{0}), 0);
        EXPECT_GT(std::count_if(near.begin(), near.end(), [](std::uint8_t v) { return v != 0; }), 0);
      }
    }
  }
}

// The plain and damage loops run over whole vectors (Segment::lanes): the
// points past a segment's end are computed and dropped.  A segment's lanes
// are its length rounded up to kVectorLanes only where every neighbour of
// the extra points is a grid cell, and the forces (with bonds breaking), the
// broken bonds, the energy density and the linear force are bitwise those of
// loops that stop at each segment's end.
// The polycrystal and, for deep segments, the single crystal.
TEST(KernelPaths, WholeVectorLanesGiveTheExactLengthsBits) {
  for (const bool grains : {true, false}) {
    for (const std::string layout : {"arrays", "pieces"}) {
      for (const std::string material : {"osb_cubic", "bb_cubic"}) {
        SCOPED_TRACE(material + " " + layout + (grains ? " polycrystal" : " single crystal"));
        const std::vector<std::string> sets{"lattice.shallow_bonds=" + layout};
        std::string text = cracked_polycrystal(material);
        if (!grains) {  // rows of 100 points: deep runs of more than kMinDeepRun
          const auto at = text.find("[microstructure]");
          text.erase(at, text.find("[damage]") - at);
          const std::string box = "min = [-1.25e-3, -1.25e-3]\nmax = [1.25e-3, 1.25e-3]";
          text.replace(text.find(box), box.size(), "min = [-2.5e-3, -1.25e-3]\nmax = [2.5e-3, 1.25e-3]");
        }
        auto lanes = model_from_text(text, true, sets);
        auto exact = model_from_text(text, true, sets);
        const BondSystem& B = lanes->bonds;
        const std::ptrdiff_t max_lin = *std::max_element(B.stencil.lin.begin(), B.stencil.lin.end());
        int padded_deep = 0, padded_shallow = 0;
        for (const Segment& s : B.segments) {
          const int whole = (s.length + kVectorLanes - 1) / kVectorLanes * kVectorLanes;
          if (s.lanes == s.length) continue;
          EXPECT_EQ(s.lanes, whole);
          EXPECT_LE(s.cell0 + max_lin + s.lanes, static_cast<std::ptrdiff_t>(lanes->grid.cells()));
          (s.deep ? padded_deep : padded_shallow) += 1;
        }
        if (!grains) {
          EXPECT_GT(padded_deep, 0);
        }
        EXPECT_GT(padded_shallow, 0);
        for (Segment& s : exact->bonds.segments) s.lanes = s.length;
        for (Model* m : {lanes.get(), exact.get()}) {
          stretch(*m, 1e-6, grains ? 2e-2 : 1e-1);  // a single crystal has no weaker boundaries
          m->internal_force(true);
        }
        EXPECT_TRUE(bitwise_equal(lanes->fields.fx, exact->fields.fx));
        EXPECT_TRUE(bitwise_equal(lanes->fields.fy, exact->fields.fy));
        expect_same_broken_bonds(*lanes, *exact, 500);
        EXPECT_TRUE(lanes->bonds.alive == exact->bonds.alive);
        std::vector<double> w_lanes, w_exact;
        lanes->energy_density(w_lanes);
        exact->energy_density(w_exact);
        EXPECT_TRUE(bitwise_equal(w_lanes, w_exact));
        for (Model* m : {lanes.get(), exact.get()}) {
          Fields& f = m->fields;
          m->linear_force(f.ux.data(), f.uy.data(), f.fx.data(), f.fy.data());
        }
        EXPECT_TRUE(bitwise_equal(lanes->fields.fx, exact->fields.fx));
        EXPECT_TRUE(bitwise_equal(lanes->fields.fy, exact->fields.fy));
      }
    }
  }
}

// Allocate only what the scene needs: a damage-free scene without
// pre-cracks holds no bond state, a static one no velocities.
TEST(KernelPaths, DamageFreeSceneHoldsNoBondState) {
  const std::string head =
      "[scene]\nthickness = 1.0e-4\n[lattice]\nspacing = 5.0e-5\nhorizon_factor = 3.0\n"
      "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [1.0e-2, 1.0e-3]\n"  // rows of 200 points
      "[material]\ntype = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\n";
  const std::string tail =
      "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-1.0, 0.0]\n"
      "[solver]\ntype = \"velocity_verlet\"\nsteps = 1\n[output]\nframes = false\npicture = false\n";
  const std::string plain = head + tail;
  auto elastic = model_from_text(plain, true);
  EXPECT_FALSE(elastic->bonds.has_bond_state);
  EXPECT_EQ(elastic->bonds.bond_state_bytes(), 0u);
  EXPECT_TRUE(elastic->bonds.alive.empty());

  auto fracturing =
      model_from_text(head + "fracture_toughness = 58.4e6\n" + tail + "[damage]\ntype = \"critical_stretch\"\n", true);
  EXPECT_TRUE(fracturing->bonds.has_bond_state);
  // One bit per bond, rounded up to 64-bit words per segment and offset:
  // a row of 200 points is a deep run of 194 (4 words) between two shallow
  // runs of 3 (a word each), 1.92 bits per bond; at most 2.
  EXPECT_GT(fracturing->bonds.bond_state_bytes(), 0u);
  EXPECT_LT(fracturing->bonds.bond_state_bytes(), fracturing->bonds.bond_count / 4);

  auto statics = model_from_text(plain, false);
  EXPECT_TRUE(statics->fields.vx.empty());
  EXPECT_TRUE(statics->fields.vy.empty());
  EXPECT_LT(statics->point_bytes(), elastic->point_bytes());
}

}  // namespace
}  // namespace pdsim::test
