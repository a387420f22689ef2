// The crack metrics of crack_analysis.hpp (theory.md §10, §14) on damage
// fields drawn by hand: every expected value follows from the drawing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pdsim/run/crack_analysis.hpp"

namespace pdsim::test {
namespace {

// A 30 x 30 lattice of material points, dx = 1, pad 2, cell (i, j) at (i, j).
struct Canvas {
  Grid grid{30, 30, 2, 1.0, {0.0, 0.0}};
  std::vector<unsigned char> cracked;
  Canvas() : cracked(grid.cells(), 0) {
    for (int j = 0; j < 30; ++j) {
      for (int i = 0; i < 30; ++i) grid.set_kind(grid.index(i, j), PointKind::Material);
    }
  }
  void mark(int i, int j) { cracked[static_cast<std::size_t>(grid.index(i, j))] = 1; }
  void column(int i, int j0, int j1) {
    for (int j = j0; j <= j1; ++j) mark(i, j);
  }
  std::vector<int> no_anchor() const { return std::vector<int>(grid.cells(), -1); }
};

TEST(CrackAnalysis, PiecesAreEightConnected) {
  Canvas c;
  c.column(5, 0, 4);
  c.mark(6, 5);  // diagonal to (5, 4): the same piece
  c.column(20, 10, 12);
  const CrackPieces p = crack_pieces(c.grid, c.cracked);
  EXPECT_EQ(p.count, 2);
  EXPECT_EQ(p.label[static_cast<std::size_t>(c.grid.index(5, 0))],
            p.label[static_cast<std::size_t>(c.grid.index(6, 5))]);
  EXPECT_NE(p.label[static_cast<std::size_t>(c.grid.index(5, 0))],
            p.label[static_cast<std::size_t>(c.grid.index(20, 11))]);
  EXPECT_EQ(p.label[static_cast<std::size_t>(c.grid.index(0, 0))], -1);
}

// Two edge cracks, as in s43: roots at the top and bottom centre.
TEST(CrackAnalysis, CracksFromTwoRootsLinkOnlyWhenOnePieceTouchesBoth) {
  Canvas c;
  auto anchor = c.no_anchor();
  anchor[static_cast<std::size_t>(c.grid.index(15, 0))] = 0;   // bottom root
  anchor[static_cast<std::size_t>(c.grid.index(15, 29))] = 1;  // top root
  c.column(15, 1, 12);
  c.column(15, 17, 28);
  auto roots = roots_of_pieces(c.grid, crack_pieces(c.grid, c.cracked), anchor);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0], std::vector<int>{0});  // touches its root through a neighbour
  EXPECT_EQ(roots[1], std::vector<int>{1});
  EXPECT_FALSE(cracks_linked(roots));
  c.column(16, 12, 17);  // the bridge, diagonal at both ends
  roots = roots_of_pieces(c.grid, crack_pieces(c.grid, c.cracked), anchor);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_EQ(roots[0], (std::vector<int>{0, 1}));
  EXPECT_TRUE(cracks_linked(roots));
}

TEST(CrackAnalysis, SeparatePiecesAreThoseApartFromRootsAndZoneAndLongerThanTwoSpacings) {
  Canvas c;
  auto anchor = c.no_anchor();
  anchor[static_cast<std::size_t>(c.grid.index(0, 15))] = 0;
  std::vector<unsigned char> zone(c.grid.cells(), 0);
  zone[static_cast<std::size_t>(c.grid.index(25, 25))] = 1;
  c.column(1, 14, 16);  // the main crack, at its root: not separate
  c.column(10, 3, 6);   // a microcrack 3 dx long: separate
  c.column(20, 3, 4);   // 1 dx long: a damaged spot, not a crack
  c.mark(14, 20);
  c.mark(15, 21);
  c.mark(16, 22);        // diagonal, sqrt(8) = 2.83 dx: separate
  c.column(25, 24, 27);  // touches the initial zone: the notch's, not separate
  const CrackPieces p = crack_pieces(c.grid, c.cracked);
  const auto roots = roots_of_pieces(c.grid, p, anchor);
  const SeparatePieces s = separate_pieces(c.grid, p, roots, zone, 2.0);
  EXPECT_EQ(s.count, 2);
  EXPECT_DOUBLE_EQ(s.largest_extent, 3.0);
}

TEST(CrackAnalysis, CentrelineIsTheMeanPositionPerRowWhateverTheBandWidth) {
  Canvas narrow, wide;
  for (int j = 0; j < 30; ++j) {
    const int mid = 10 + j / 10;  // a path that steps right by one every ten rows
    for (int d = -1; d <= 1; ++d) narrow.mark(mid + d, j);
    for (int d = -3; d <= 3; ++d) wide.mark(mid + d, j);
  }
  const Centreline a = crack_centreline(narrow.grid, narrow.cracked);
  const Centreline b = crack_centreline(wide.grid, wide.cracked);
  ASSERT_TRUE(a.rows_along_y);
  ASSERT_EQ(a.rows.size(), 30u);
  ASSERT_EQ(b.rows.size(), 30u);
  for (std::size_t k = 0; k < 30; ++k) {
    EXPECT_DOUBLE_EQ(a.rows[k].at, static_cast<double>(k));
    EXPECT_DOUBLE_EQ(a.rows[k].centre, 10.0 + static_cast<double>(k / 10));
    EXPECT_DOUBLE_EQ(b.rows[k].centre, a.rows[k].centre);  // a wider band, the same path
    EXPECT_DOUBLE_EQ(b.rows[k].high - b.rows[k].low, 6.0);
  }
  // Offsets 0, 1, 2 over ten rows each from x = 10: RMS sqrt(5/3).
  EXPECT_NEAR(centreline_deviation(a, 10.0), std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(centreline_deviation(b, 10.0), std::sqrt(5.0 / 3.0), 1e-12);
}

TEST(CrackAnalysis, AHorizontalCrackGivesItsYPerColumn) {
  Canvas c;
  for (int i = 0; i < 20; ++i) c.mark(i, 7);
  const Centreline line = crack_centreline(c.grid, c.cracked);
  EXPECT_FALSE(line.rows_along_y);
  ASSERT_EQ(line.rows.size(), 20u);
  EXPECT_DOUBLE_EQ(line.rows[3].at, 3.0);
  EXPECT_DOUBLE_EQ(line.rows[3].centre, 7.0);
  EXPECT_DOUBLE_EQ(centreline_deviation(line, 7.0), 0.0);
}

TEST(CrackAnalysis, CubicMisorientationFoldsByNinetyDegrees) {
  EXPECT_DOUBLE_EQ(cubic_misorientation_deg(0.0, 30.0), 30.0);
  EXPECT_DOUBLE_EQ(cubic_misorientation_deg(0.0, 80.0), 10.0);
  EXPECT_DOUBLE_EQ(cubic_misorientation_deg(10.0, -35.0), 45.0);
  EXPECT_DOUBLE_EQ(cubic_misorientation_deg(-45.0, 45.0), 0.0);
  EXPECT_DOUBLE_EQ(cubic_misorientation_deg(5.0, 185.0), 0.0);
}

// Three grains: 0 deg left of x = 10, 30 deg between, and 80 deg (10 deg
// from grain 0) right of x = 25.  A crack runs down the first boundary;
// the second boundary lies outside its process zone and must not count.
TEST(CrackAnalysis, MisorientationCountsOnlyBoundariesInTheProcessZone) {
  Canvas c;
  std::vector<int> grain(c.grid.cells(), 0);
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 30; ++i) grain[static_cast<std::size_t>(c.grid.index(i, j))] = i < 10 ? 0 : i < 25 ? 1 : 2;
  }
  const std::vector<double> orientation{0.0, 30.0, 80.0};
  for (int j = 0; j < 30; ++j) {
    c.mark(9, j);
    c.mark(10, j);
  }
  const auto in_crack = c.cracked;
  const BoundaryMisorientation near = boundary_misorientation(c.grid, grain, orientation, c.cracked, in_crack, 3.0);
  EXPECT_EQ(near.zone_faces, 30u);  // the 0 | 30 boundary only
  EXPECT_EQ(near.cracked_faces, 30u);
  EXPECT_DOUBLE_EQ(near.zone_mean, 30.0);
  EXPECT_DOUBLE_EQ(near.cracked_mean, 30.0);
  // A zone wide enough to reach x = 25 takes in the 30 | 80 boundary too
  // (misorientation 50 folds to 40), uncracked.
  const BoundaryMisorientation wide = boundary_misorientation(c.grid, grain, orientation, c.cracked, in_crack, 16.0);
  EXPECT_EQ(wide.zone_faces, 60u);
  EXPECT_EQ(wide.cracked_faces, 30u);
  EXPECT_DOUBLE_EQ(wide.zone_mean, 35.0);
  EXPECT_DOUBLE_EQ(wide.cracked_mean, 30.0);
}

}  // namespace
}  // namespace pdsim::test
