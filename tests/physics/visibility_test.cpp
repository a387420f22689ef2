// The visibility rule (docs/theory.md §4; issue 18, item 5): a full-width
// slot 0.4 mm high at delta = 0.6 mm kept 116 bonds across it, and the lower
// half moved with the upper.  A bond whose segment leaves the body does not
// exist: none crosses the slot, the halves are apart, and the removed bonds
// count toward no damage.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/test_helpers.hpp"
#include "pdsim/geometry/visibility.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// A 4 x 4 mm plate, dx = 0.2 mm, m = 3 (delta = 0.6 mm), with a slot
// y in [1.8, 2.2] mm across its whole width: the rows at y = 1.7 and 2.3 mm
// stay, 0.6 mm apart, within a horizon of each other.  The top is pulled.
std::string slotted(const std::string& kernel, const std::string& extra = "") {
  return "[scene]\nthickness = 1.0e-3\n[lattice]\nspacing = 2.0e-4\nhorizon_factor = 3.0\nkernel = \"" + kernel +
         "\"\n[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [4.0e-3, 4.0e-3]\n"
         "[[body.cutout]]\nname = \"slot\"\nshape = \"rectangle\"\nmin = [-1.0e-4, 1.8e-3]\nmax = [4.1e-3, 2.2e-3]\n"
         "[material]\ntype = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\nfracture_toughness = "
         "50.0e6\n" +
         extra +
         "[[boundary]]\nname = \"pull\"\ntype = \"velocity\"\nside = \"top\"\nvelocity = [0.0, 1.0]\n"
         "[solver]\ntype = \"velocity_verlet\"\nsteps = 200\n[output]\nframes = false\npicture = false\n";
}

TEST(Visibility, ASegmentThroughACutoutLeavesTheBody) {
  const auto m = model_from_text(slotted("stencil"));
  const Body& body = m->body;
  EXPECT_FALSE(segment_in_body(body, {1.0e-3, 1.7e-3}, {1.0e-3, 2.3e-3}, 1.0e-5));
  EXPECT_FALSE(segment_in_body(body, {1.0e-3, 1.7e-3}, {1.4e-3, 2.3e-3}, 1.0e-5));
  EXPECT_TRUE(segment_in_body(body, {1.0e-3, 1.1e-3}, {1.0e-3, 1.7e-3}, 1.0e-5));
  EXPECT_TRUE(segment_in_body(body, {1.0e-3, 2.3e-3}, {1.6e-3, 2.5e-3}, 1.0e-5));
}

TEST(Visibility, NoBondCrossesTheSlot) {
  const auto m = model_from_text(slotted("neighbour_list"), true);
  const NeighbourList& l = m->bonds.list;
  ASSERT_FALSE(l.point.empty());
  std::size_t across = 0;
  for (std::size_t p = 0; p < l.point.size(); ++p) {
    const double yk = m->grid.position(l.point[p]).y;
    for (std::size_t q = l.begin[p]; q < l.begin[p + 1]; ++q) {
      const double yj = m->grid.position(l.neighbour[q]).y;
      across += (yk < 2.0e-3) != (yj < 2.0e-3);
    }
  }
  EXPECT_EQ(across, 0u);
  EXPECT_GT(m->hidden_bonds.size(), 100u);
  // Symmetric: every hidden bond is hidden from both ends.
  const Stencil& st = m->bonds.stencil;
  for (auto k : m->points) {
    for (int o = 0; o < st.size(); ++o) {
      if (m->hidden_bonds.hidden(k, o)) {
        EXPECT_TRUE(m->hidden_bonds.hidden(k + st.lin[o], st.opposite[o]));
      }
    }
  }
}

// Pulled at the top for 200 steps: the lower half, joined to the upper by
// no bond, has not moved at all; the upper has.
TEST(Visibility, TheHalvesOfASlottedPlateAreApart) {
  for (const char* kernel : {"stencil", "neighbour_list"}) {
    SCOPED_TRACE(kernel);
    const auto r = run_in_process(slotted(kernel), {}, 1);
    ASSERT_EQ(r.code, 0);
    const Model& m = r.model();
    double lower = 0.0, upper = 0.0;
    for (auto c : m.points) {
      const double y = m.grid.position(c).y, u = std::abs(m.fields.uy[c]);
      (y < 2.0e-3 ? lower : upper) = std::max(y < 2.0e-3 ? lower : upper, u);
    }
    EXPECT_EQ(lower, 0.0);
    EXPECT_GT(upper, 0.0);
  }
}

// A non-convex outline: a U of two prongs 0.4 mm apart (the gap is outside
// the polygon), at delta = 0.6 mm.  No bond jumps the gap.
TEST(Visibility, NoBondJumpsTheGapOfANonConvexOutline) {
  const std::string text =
      edited(slotted("neighbour_list"),
             "shape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [4.0e-3, 4.0e-3]\n[[body.cutout]]\n"
             "name = \"slot\"\nshape = \"rectangle\"\nmin = [-1.0e-4, 1.8e-3]\nmax = [4.1e-3, 2.2e-3]\n",
             "shape = \"polygon\"\nvertices = [[0.0, 0.0], [4.0e-3, 0.0], [4.0e-3, 1.8e-3], "
             "[1.0e-3, 1.8e-3], [1.0e-3, 2.2e-3], [4.0e-3, 2.2e-3], [4.0e-3, 4.0e-3], [0.0, 4.0e-3]]\n");
  const auto m = model_from_text(text, true);
  const NeighbourList& l = m->bonds.list;
  std::size_t across = 0;
  for (std::size_t p = 0; p < l.point.size(); ++p) {
    const Vec2 xk = m->grid.position(l.point[p]);
    for (std::size_t q = l.begin[p]; q < l.begin[p + 1]; ++q) {
      const Vec2 xj = m->grid.position(l.neighbour[q]);
      // Both ends right of the U's base (x > 1.2 mm), on either side of the gap.
      across += std::min(xk.x, xj.x) > 1.2e-3 && (xk.y < 2.0e-3) != (xj.y < 2.0e-3);
    }
  }
  EXPECT_EQ(across, 0u);
  EXPECT_GT(m->hidden_bonds.size(), 0u);
}

// The removed bonds never existed: with damage on, nothing is damaged or
// broken at t = 0 beside the slot.
TEST(Visibility, HiddenBondsCountTowardNoDamage) {
  const auto m = model_from_text(slotted("stencil", "[damage]\ntype = \"critical_stretch\"\n"), true);
  const auto phi = m->damage_index();
  for (auto c : m->points) EXPECT_EQ(phi[c], 0.0);
  std::size_t broken = 0, inter = 0;
  m->broken_bond_counts(broken, inter);
  EXPECT_EQ(broken, 0u);
}

}  // namespace
}  // namespace pdsim::test
