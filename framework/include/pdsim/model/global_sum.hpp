#pragma once
// Global sums of a run (docs/mpi.md "Global sums"): every sum a run reports
// or decides on (energies, external work, crack metrics, the residuals and
// dot products of the static solvers, the stable step) is the sum of
// partial sums over blocks of kRowsPerSumBlock lattice rows, added in the
// global block order.  A block is a band of rows of the whole lattice, the
// same for any thread or rank count: one process adds its blocks in that
// order, and a subdomain's ranks gather every rank's partials in that order
// before they add them, so both give the same bits.
//
// This header is in the core so that integrator plugins reach it through
// Model::sums; the run layer gives it the gather of its ranks.
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "pdsim/lattice/grid.hpp"

namespace pdsim {

// Lattice rows per block: small, so that subdomains cut at block edges can
// be balanced finely; each block adds its points in row-major order.
constexpr int kRowsPerSumBlock = 4;

class GlobalSum {
 public:
  // Every rank's partials, concatenated in rank order (the ranks hold
  // increasing bands of blocks); null on one process.
  using Gather = std::function<std::vector<double>(const std::vector<double>& mine)>;
  // The largest of every rank's value; null on one process.
  using Max = std::function<double(double mine)>;

  GlobalSum() = default;
  // The blocks of the global lattice rows [first_row, first_row + rows)
  // that this process owns (first_row a multiple of kRowsPerSumBlock), on
  // a grid whose row 0 is global row grid_row0.
  GlobalSum(int grid_row0, int first_row, int rows);
  void set_ranks(Gather gather, Max max);

  // Sums of K terms over the cells (sorted row-major, owned by this
  // process): add(c, acc) adds point c's terms to acc.
  template <std::size_t K, class Add>
  std::array<double, K> over(const Grid& g, const std::vector<std::ptrdiff_t>& cells, Add&& add) const {
    std::vector<double> partials(static_cast<std::size_t>(blocks_) * K, 0.0);
    int row = -1;
    double* acc = nullptr;
    for (const auto c : cells) {
      if (const int j = g.j_of(c); j != row) {
        row = j;
        acc = partials.data() + static_cast<std::size_t>(block_of(j)) * K;
      }
      std::array<double, K> terms{};
      add(c, terms);
      for (std::size_t k = 0; k < K; ++k) acc[k] += terms[k];
    }
    const std::vector<double> totals = combine(partials, static_cast<int>(K));
    std::array<double, K> out{};
    for (std::size_t k = 0; k < K; ++k) out[k] = totals[k];
    return out;
  }
  // One sum: value(c) per cell.
  template <class Value>
  double sum(const Grid& g, const std::vector<std::ptrdiff_t>& cells, Value&& value) const {
    return over<1>(g, cells, [&](std::ptrdiff_t c, std::array<double, 1>& t) { t[0] = value(c); })[0];
  }
  // The K totals of per-block partials ([block][K], this process's blocks),
  // added in the global block order.
  std::vector<double> combine(const std::vector<double>& partials, int K) const;
  // The largest value over the ranks (exact, in any order).
  double max(double mine) const { return max_ ? max_(mine) : mine; }

  int blocks() const { return blocks_; }

 private:
  int block_of(int local_row) const;

  int grid_row0_ = 0;
  int first_block_ = 0;
  int blocks_ = 0;
  Gather gather_;
  Max max_;
};

}  // namespace pdsim
