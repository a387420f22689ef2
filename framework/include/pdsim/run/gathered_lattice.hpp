#pragma once
// The whole lattice, where a run reads it whole: the fem reference of
// `pdsim compare`, which runs on rank 0 alone (docs/mpi.md "Compare over
// ranks").  On one process it is the model's own grid and points.  On
// several ranks rank 0 holds a grid of the whole lattice (its kinds: one
// byte per cell, gathered once) and its point list, and a per-point value
// is gathered onto it from the ranks that own the points, each rank's
// points in row-major order: the ranks' bands increase, so rank order is
// the global row-major order.  The other ranks take part in the gathers
// and hold nothing.
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "pdsim/lattice/grid.hpp"
#include "pdsim/model/model.hpp"

namespace pdsim {

class GatheredLattice {
 public:
  // Collective on several ranks: every rank builds one, in the same order.
  explicit GatheredLattice(const Model& m);

  // Whether this process holds the whole lattice (one process, or rank 0).
  bool here() const { return !links_ || links_->rank == 0; }
  const Grid& grid() const { return links_ ? whole_ : model_->grid; }
  const std::vector<std::ptrdiff_t>& points() const { return links_ ? points_ : model_->points; }

  // A per-cell array of the model (values at its owned points) as a
  // per-cell array of grid(), on the process that holds it; empty on the
  // others.  Collective.
  template <class T>
  std::vector<T> per_cell(std::vector<T> mine) const {
    if (!links_) return mine;
    std::vector<std::uint8_t> bytes(model_->points.size() * sizeof(T));
    for (std::size_t p = 0; p < model_->points.size(); ++p) {
      std::memcpy(bytes.data() + p * sizeof(T), &mine[static_cast<std::size_t>(model_->points[p])], sizeof(T));
    }
    const std::vector<std::uint8_t> all = gather(bytes, sizeof(T));
    std::vector<T> out;
    if (!here()) return out;
    out.assign(whole_.cells(), T{});
    for (std::size_t p = 0; p < points_.size(); ++p) {
      std::memcpy(&out[static_cast<std::size_t>(points_[p])], all.data() + p * sizeof(T), sizeof(T));
    }
    return out;
  }
  // A count over every rank.  Collective.
  std::int64_t sum(std::int64_t mine) const { return links_ ? links_->sum_all(mine) : mine; }
  // What the process holding the lattice decided, on every rank.  Collective.
  bool agree(bool decided_here) const {
    return links_ ? links_->max_all(here() && decided_here ? 1.0 : 0.0) > 0.0 : decided_here;
  }

 private:
  // Every rank's bytes on rank 0, checked against the points it holds.
  std::vector<std::uint8_t> gather(const std::vector<std::uint8_t>& mine, std::size_t per_point) const;

  const Model* model_;
  std::shared_ptr<const RankLinks> links_;  // null: one process
  Grid whole_;                              // several ranks, rank 0: the whole lattice
  std::vector<std::ptrdiff_t> points_;      // its points, row-major
};

}  // namespace pdsim
