#pragma once
// Crack metrics that read the shape of the damage field (theory.md §10,
// §14): pieces of cracked points, the link-up of cracks grown from
// different roots, separately growing pieces, the crack's centreline and
// the misorientation of the grain boundaries in its process zone.  Pure
// functions of per-cell arrays over a Grid, so that each is tested on a
// constructed damage field (tests/framework/crack_analysis_test.cpp).
#include <cstddef>
#include <vector>

#include "pdsim/lattice/grid.hpp"

namespace pdsim {

// 8-connected sets of cracked cells.  label[c] is the piece of cell c, -1
// where c is not cracked; pieces are numbered in row-major order of their
// first cell, so the numbering is deterministic.
struct CrackPieces {
  std::vector<int> label;
  int count = 0;
};
CrackPieces crack_pieces(const Grid& grid, const std::vector<unsigned char>& cracked);

// For every piece, the roots it touches: anchor[c] is the root that cell
// c belongs to (-1: none), and a piece touches root r when one of its
// cells, or one of their 8 neighbours, is anchored to r.  Sorted, unique.
std::vector<std::vector<int>> roots_of_pieces(const Grid& grid, const CrackPieces& pieces,
                                              const std::vector<int>& anchor);
// Cracks from two different roots have linked: one piece touches both.
bool cracks_linked(const std::vector<std::vector<int>>& roots_of_pieces);

// Pieces that touch no root and no cell of `excluded` (the initial damage
// zone and its neighbours) and span at least `min_extent` (the diagonal of
// their bounding box, measured between cell centres): microcracks growing
// apart from the main crack.  Single damaged points are not a crack.
struct SeparatePieces {
  int count = 0;
  double largest_extent = 0.0;
};
SeparatePieces separate_pieces(const Grid& grid, const CrackPieces& pieces,
                               const std::vector<std::vector<int>>& roots_of_pieces,
                               const std::vector<unsigned char>& excluded, double min_extent);

// The centreline of a crack given as a set of cells: for a crack longer
// along y than along x, the mean x of its cells in each lattice row (the
// crack's x per row); otherwise the mean y in each column.  Unlike the
// width of the damaged band, the centreline does not grow with the horizon.
struct CentrelineRow {
  double at = 0.0;      // y of the row (x of the column)
  double centre = 0.0;  // mean x (y) of the crack's cells there
  double low = 0.0, high = 0.0;
  int points = 0;
};
struct Centreline {
  bool rows_along_y = true;  // true: x per row; false: y per column
  std::vector<CentrelineRow> rows;
};
Centreline crack_centreline(const Grid& grid, const std::vector<unsigned char>& in_crack);
// Root-mean-square distance of the centre from the straight path through
// `reference` (an x for rows along y, else a y); 0 for an empty centreline.
double centreline_deviation(const Centreline& line, double reference);

// In-plane misorientation of two cubic grains, degrees in [0, 45]: the
// fourfold symmetry makes 90 deg apart the same crystal.
double cubic_misorientation_deg(double a_deg, double b_deg);

// Grain-boundary faces (pairs of 4-neighbour cells of different grains) in
// the process zone of a crack, the cells within `zone_radius` of a cell of
// the crack: their mean misorientation, and that of the faces the crack
// runs along (both cells cracked).  A crack that prefers high-angle
// boundaries shows cracked_mean above zone_mean.
struct BoundaryMisorientation {
  double zone_mean = 0.0, cracked_mean = 0.0;
  std::size_t zone_faces = 0, cracked_faces = 0;
};
BoundaryMisorientation boundary_misorientation(const Grid& grid, const std::vector<int>& grain,
                                               const std::vector<double>& orientation_deg,
                                               const std::vector<unsigned char>& cracked,
                                               const std::vector<unsigned char>& in_crack, double zone_radius);

}  // namespace pdsim
