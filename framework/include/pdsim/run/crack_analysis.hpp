#pragma once
// Crack metrics that read the shape of the damage field (theory.md §10,
// §14): pieces of cracked points, the link-up of cracks grown from
// different roots, separately growing pieces, the crack's centreline and
// the misorientation of the grain boundaries in its process zone.  Pure
// functions of sparse sets of cells, so that each is tested on a
// constructed damage field (tests/framework/crack_analysis_test.cpp), and
// so that the process that evaluates them holds only the cells that matter
// (the cracked ones, the initial damage zone, the anchors), never the whole
// lattice: on several ranks the ranks send rank 0 their own such cells
// (docs/mpi.md "Damage over ranks").
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdsim/lattice/grid.hpp"
#include "pdsim/util/vec2.hpp"

namespace pdsim {

// A cell of the whole lattice by its id i + j * nx, j the lattice row: ids
// ascend in the global row-major order, which is the order of every point
// list on one process and, concatenated in rank order, on several ranks.
struct LatticeFrame {
  int nx = 0, ny = 0;  // the whole lattice's cells, fictitious layers included
  double dx = 1.0;
  Vec2 origin{};  // centre of cell (0, 0), as Grid::origin

  // The frame of the whole lattice a grid is part of (all of it on one
  // process, a band of its rows on a rank: total_rows rows in all).
  static LatticeFrame of(const Grid& grid, int total_rows);
  std::int64_t id(int i, int j) const { return i + static_cast<std::int64_t>(j) * nx; }
  // The id of a grid's cell (the grid's rows are lattice rows from row0).
  std::int64_t id(const Grid& grid, std::ptrdiff_t c) const { return id(grid.i_of(c), grid.global_row(c)); }
  int i_of(std::int64_t id) const { return static_cast<int>(id % nx); }
  int j_of(std::int64_t id) const { return static_cast<int>(id / nx); }
  // Bit for bit Grid::position of the cell.
  Vec2 position(std::int64_t id) const { return {origin.x + i_of(id) * dx, origin.y + j_of(id) * dx}; }
  // The 8 neighbours inside the lattice, rows from below, each row from the
  // left (the order the flood fills visit them in).
  template <class F>
  void for_each_neighbour(std::int64_t id, F&& f) const {
    const int i = i_of(id), j = j_of(id);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di || dj) && i + di >= 0 && i + di < nx && j + dj >= 0 && j + dj < ny) f(this->id(i + di, j + dj));
      }
    }
  }
};

// A set of cells, ids ascending.
using CellSet = std::vector<std::int64_t>;
// Where id sits in the set, -1 when it is not in it.
std::ptrdiff_t find_cell(const CellSet& set, std::int64_t id);
inline bool contains(const CellSet& set, std::int64_t id) {
  return find_cell(set, id) >= 0;
}
// The cells of the set and their 8 neighbours in the lattice.
CellSet with_neighbours(const LatticeFrame& frame, const CellSet& set);

// The root each cell of a set is anchored to (the pre-crack or notch it
// lies at): root[k] for cells[k].
struct CellAnchors {
  CellSet cells;
  std::vector<int> root;
  int at(std::int64_t id) const;  // -1: none
};

// 8-connected sets of cracked cells.  label[k] is the piece of cracked[k];
// pieces are numbered in row-major order of their first cell, so the
// numbering is deterministic.
struct CrackPieces {
  std::vector<int> label;
  int count = 0;
};
CrackPieces crack_pieces(const LatticeFrame& frame, const CellSet& cracked);

// For every piece, the roots it touches: a piece touches root r when one
// of its cells, or one of their 8 neighbours, is anchored to r.  Sorted,
// unique.
std::vector<std::vector<int>> roots_of_pieces(const LatticeFrame& frame, const CellSet& cracked,
                                              const CrackPieces& pieces, const CellAnchors& anchors);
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
SeparatePieces separate_pieces(const LatticeFrame& frame, const CellSet& cracked, const CrackPieces& pieces,
                               const std::vector<std::vector<int>>& roots_of_pieces, const CellSet& excluded,
                               double min_extent);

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
Centreline crack_centreline(const LatticeFrame& frame, const CellSet& in_crack);
// Root-mean-square distance of the centre from the straight path through
// `reference` (an x for rows along y, else a y); 0 for an empty centreline.
double centreline_deviation(const Centreline& line, double reference);

// In-plane misorientation of two cubic grains, degrees in [0, 45]: the
// fourfold symmetry makes 90 deg apart the same crystal.
double cubic_misorientation_deg(double a_deg, double b_deg);

// Grain-boundary faces (pairs of 4-neighbour cells of different grains) in
// the process zone of a crack, the cells within `zone_radius` of a cell of
// the crack: each face's misorientation, and whether the crack runs along
// it (both cells cracked).  The faces of the cells of rows [first_row,
// end_row) of `grid` (its owned rows; the rows above them must be in the
// grid too, as a rank's ghost rows are), each cell's right face then its
// upper one, in row-major order: the faces of the ranks' bands, in rank
// order, are those of the whole lattice in its order.  grain is per cell
// of the grid.
struct BoundaryFace {
  double misorientation_deg = 0.0;
  bool cracked = false;
};
std::vector<BoundaryFace> process_zone_faces(const Grid& grid, int first_row, int end_row,
                                             const std::vector<int>& grain, const std::vector<double>& orientation_deg,
                                             const LatticeFrame& frame, const CellSet& cracked, const CellSet& in_crack,
                                             double zone_radius);
// Their mean misorientation, and that of the cracked ones: a crack that
// prefers high-angle boundaries shows cracked_mean above zone_mean.  Summed
// in the order given.
struct BoundaryMisorientation {
  double zone_mean = 0.0, cracked_mean = 0.0;
  std::size_t zone_faces = 0, cracked_faces = 0;
};
BoundaryMisorientation mean_misorientation(const std::vector<BoundaryFace>& faces);

}  // namespace pdsim
