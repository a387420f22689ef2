#pragma once
// The part of a lattice one rank holds when a scene runs on several ranks
// (docs/mpi.md "Subdomains"): a band of whole lattice rows, cut at the edges
// of the global-sum blocks and balanced by bond count, plus ghost rows on
// either side.  Two horizons of ghost rows hold what the owned points' bonds
// read at set-up (the families, grains and corrections of the points within
// one horizon); one horizon of them is refreshed from the neighbour ranks
// before every force evaluation (displacements) and between its two phases
// (dilatations).
#include <cstdint>
#include <functional>
#include <vector>

namespace pdsim {

// The collectives of the ranks a model is split over, given by the run
// layer (pdsim/parallel/ranks.hpp); the core calls no MPI itself.
struct RankLinks {
  int rank = 0;
  int count = 1;
  std::function<std::vector<double>(const std::vector<double>&)> gather_all;  // rank order
  std::function<double(double)> max_all;
  std::function<std::int64_t(std::int64_t)> sum_all;
  // Every rank's bytes in rank order on rank 0, empty on the others.
  std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)> gather_to_root;
  // Rank 0's bytes on every rank (the others' argument is ignored).
  std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)> broadcast_from_root;
  // Sends to rank `to`, receives from rank `from` (-1: none).
  std::function<void(int to, const std::vector<double>& send, int from, std::vector<double>& receive)> exchange;
};

// The smallest of every rank's value: the largest of their negations, exact
// in any order, as max_all is.
inline double min_all(const RankLinks& links, double mine) {
  return -links.max_all(-mine);
}

struct Subdomain {
  int rank = 0, ranks = 1;
  int first_row = 0, end_row = 0;  // owned rows of the whole lattice, [first, end)
  int row0 = 0, rows = 0;          // the rows this rank's grid holds (owned and ghosts)
  int halo = 0;                    // ghost rows refreshed before each evaluation: one horizon
  int total_rows = 0;              // rows of the whole lattice
  bool split() const { return ranks > 1; }
  // Owned rows in this rank's grid.
  int first_local() const { return first_row - row0; }
  int end_local() const { return end_row - row0; }
};

// The owned rows of every rank: cuts[r] to cuts[r + 1] for rank r, at
// multiples of `block` rows, so that the ranks' bond counts (weight per
// row) are as even as the blocks allow; every rank gets at least
// min_rows rows.  Empty when the lattice is too small for that.
std::vector<int> balanced_row_cuts(const std::vector<double>& row_weight, int ranks, int block, int min_rows);

}  // namespace pdsim
