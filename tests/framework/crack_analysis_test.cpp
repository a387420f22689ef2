// The crack metrics of crack_analysis.hpp (theory.md §10, §14) on damage
// fields drawn by hand: every expected value follows from the drawing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "pdsim/run/crack_analysis.hpp"

namespace pdsim::test {
namespace {

// A 30 x 30 lattice of material points, dx = 1, cell (i, j) at (i, j).
struct Canvas {
  LatticeFrame frame{30, 30, 1.0, {0.0, 0.0}};
  std::set<std::int64_t> marked;
  std::map<std::int64_t, int> anchored;
  void mark(int i, int j) { marked.insert(frame.id(i, j)); }
  void column(int i, int j0, int j1) {
    for (int j = j0; j <= j1; ++j) mark(i, j);
  }
  void anchor(int i, int j, int root) { anchored[frame.id(i, j)] = root; }
  CellSet cracked() const { return {marked.begin(), marked.end()}; }
  CellAnchors anchors() const {
    CellAnchors a;
    for (const auto& [id, root] : anchored) {
      a.cells.push_back(id);
      a.root.push_back(root);
    }
    return a;
  }
  int label_at(const CrackPieces& p, int i, int j) const {
    const auto k = find_cell(cracked(), frame.id(i, j));
    return k < 0 ? -1 : p.label[static_cast<std::size_t>(k)];
  }
};

TEST(CrackAnalysis, PiecesAreEightConnected) {
  Canvas c;
  c.column(5, 0, 4);
  c.mark(6, 5);  // diagonal to (5, 4): the same piece
  c.column(20, 10, 12);
  c.mark(29, 3);
  c.mark(0, 4);  // the row above's first cell is no neighbour of (29, 3)
  const CrackPieces p = crack_pieces(c.frame, c.cracked());
  EXPECT_EQ(p.count, 4);
  EXPECT_EQ(c.label_at(p, 5, 0), c.label_at(p, 6, 5));
  EXPECT_NE(c.label_at(p, 5, 0), c.label_at(p, 20, 11));
  EXPECT_NE(c.label_at(p, 29, 3), c.label_at(p, 0, 4));
  EXPECT_EQ(c.label_at(p, 0, 0), -1);
  EXPECT_EQ(c.label_at(p, 5, 0), 0);  // numbered by first cell, row-major
  EXPECT_EQ(c.label_at(p, 29, 3), 1);
}

// Two edge cracks, as in s43: roots at the top and bottom centre.
TEST(CrackAnalysis, CracksFromTwoRootsLinkOnlyWhenOnePieceTouchesBoth) {
  Canvas c;
  c.anchor(15, 0, 0);   // bottom root
  c.anchor(15, 29, 1);  // top root
  c.column(15, 1, 12);
  c.column(15, 17, 28);
  auto roots = roots_of_pieces(c.frame, c.cracked(), crack_pieces(c.frame, c.cracked()), c.anchors());
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0], std::vector<int>{0});  // touches its root through a neighbour
  EXPECT_EQ(roots[1], std::vector<int>{1});
  EXPECT_FALSE(cracks_linked(roots));
  c.column(16, 12, 17);  // the bridge, diagonal at both ends
  roots = roots_of_pieces(c.frame, c.cracked(), crack_pieces(c.frame, c.cracked()), c.anchors());
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_EQ(roots[0], (std::vector<int>{0, 1}));
  EXPECT_TRUE(cracks_linked(roots));
}

TEST(CrackAnalysis, SeparatePiecesAreThoseApartFromRootsAndZoneAndLongerThanTwoSpacings) {
  Canvas c;
  c.anchor(0, 15, 0);
  const CellSet zone{c.frame.id(25, 25)};
  c.column(1, 14, 16);  // the main crack, at its root: not separate
  c.column(10, 3, 6);   // a microcrack 3 dx long: separate
  c.column(20, 3, 4);   // 1 dx long: a damaged spot, not a crack
  c.mark(14, 20);
  c.mark(15, 21);
  c.mark(16, 22);        // diagonal, sqrt(8) = 2.83 dx: separate
  c.column(25, 24, 27);  // touches the initial zone: the notch's, not separate
  const CrackPieces p = crack_pieces(c.frame, c.cracked());
  const auto roots = roots_of_pieces(c.frame, c.cracked(), p, c.anchors());
  const SeparatePieces s = separate_pieces(c.frame, c.cracked(), p, roots, zone, 2.0);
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
  const Centreline a = crack_centreline(narrow.frame, narrow.cracked());
  const Centreline b = crack_centreline(wide.frame, wide.cracked());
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
  const Centreline line = crack_centreline(c.frame, c.cracked());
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
// from grain 0) right of x = 25, on a band of rows [row0, row0 + ny) of the
// lattice of Canvas (all of it by default).  With a layer row, the middle
// grain is a fourth one, at 55 deg, from that row up.
struct Grains {
  Grid grid;
  std::vector<int> grain;
  explicit Grains(int row0 = 0, int ny = 30, int layer_row = 30)
      : grid(30, ny, 2, 1.0, {0.0, 0.0}, row0), grain(grid.cells(), 0) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < 30; ++i) {
        grid.set_kind(grid.index(i, j), PointKind::Material);
        const int middle = j + row0 < layer_row ? 1 : 3;
        grain[static_cast<std::size_t>(grid.index(i, j))] = i < 10 ? 0 : i < 25 ? middle : 2;
      }
    }
  }
};
const std::vector<double> kOrientation{0.0, 30.0, 80.0, 55.0};

// A crack runs down the first boundary; the second boundary lies outside
// its process zone and must not count.
TEST(CrackAnalysis, MisorientationCountsOnlyBoundariesInTheProcessZone) {
  Canvas c;
  const Grains g;
  for (int j = 0; j < 30; ++j) {
    c.mark(9, j);
    c.mark(10, j);
  }
  const CellSet in_crack = c.cracked();
  auto mean = [&](double radius) {
    return mean_misorientation(
        process_zone_faces(g.grid, 0, 30, g.grain, kOrientation, c.frame, c.cracked(), in_crack, radius));
  };
  const BoundaryMisorientation near = mean(3.0);
  EXPECT_EQ(near.zone_faces, 30u);  // the 0 | 30 boundary only
  EXPECT_EQ(near.cracked_faces, 30u);
  EXPECT_DOUBLE_EQ(near.zone_mean, 30.0);
  EXPECT_DOUBLE_EQ(near.cracked_mean, 30.0);
  // A zone wide enough to reach x = 25 takes in the 30 | 80 boundary too
  // (misorientation 50 folds to 40), uncracked.
  const BoundaryMisorientation wide = mean(16.0);
  EXPECT_EQ(wide.zone_faces, 60u);
  EXPECT_EQ(wide.cracked_faces, 30u);
  EXPECT_DOUBLE_EQ(wide.zone_mean, 35.0);
  EXPECT_DOUBLE_EQ(wide.cracked_mean, 30.0);
}

// The faces of bands of rows, each band's grid holding ghost rows beside
// it as a rank's does, are those of the whole lattice in its order: a
// slanted crack whose process zone crosses both band edges, and a grain
// boundary along the first edge, whose faces (cracked ones among them) the
// band below reads from its ghost row.
TEST(CrackAnalysis, ProcessZoneFacesOfBandsOfRowsAreThoseOfTheWholeLattice) {
  Canvas c;
  for (int j = 0; j < 30; ++j) {
    c.mark(5 + j / 2, j);
    c.mark(6 + j / 2, j);
    if (j % 3 == 0) c.mark(25, j);  // cracked cells beside the 30 | 80 boundary
  }
  c.mark(24, 10);
  const CellSet in_crack = c.cracked();
  const int cuts[] = {0, 15, 22, 30}, ghosts = 2;
  const Grains whole(0, 30, cuts[1]);
  const auto expected =
      process_zone_faces(whole.grid, 0, 30, whole.grain, kOrientation, c.frame, c.cracked(), in_crack, 6.0);
  ASSERT_GT(expected.size(), 40u);
  std::vector<BoundaryFace> bands;
  for (int b = 0; b < 3; ++b) {
    const int row0 = std::max(0, cuts[b] - ghosts), end = std::min(30, cuts[b + 1] + ghosts);
    const Grains band(row0, end - row0, cuts[1]);
    const auto mine = process_zone_faces(band.grid, cuts[b] - row0, cuts[b + 1] - row0, band.grain, kOrientation,
                                         c.frame, c.cracked(), in_crack, 6.0);
    bands.insert(bands.end(), mine.begin(), mine.end());
  }
  ASSERT_EQ(bands.size(), expected.size());
  std::size_t cracked = 0;
  for (std::size_t k = 0; k < bands.size(); ++k) {
    EXPECT_EQ(bands[k].misorientation_deg, expected[k].misorientation_deg) << k;
    EXPECT_EQ(bands[k].cracked, expected[k].cracked) << k;
    cracked += expected[k].cracked;
  }
  EXPECT_GT(cracked, 0u);
  EXPECT_LT(cracked, expected.size());
}

}  // namespace
}  // namespace pdsim::test
