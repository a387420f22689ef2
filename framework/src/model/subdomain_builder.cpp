// The set-up of a subdomain (pdsim/model/subdomain.hpp, docs/mpi.md
// "Subdomains"): which rows this rank owns, the sums over the ranks of its
// set-up, and what it keeps of the ghost rows once the bonds are built.
#include <algorithm>

#include "model_builder.hpp"
#include "pdsim/core/errors.hpp"

namespace pdsim {

std::int64_t ModelBuilder::sum_over_ranks(std::int64_t mine) const {
  return m_->subdomain.split() ? m_->links->sum_all(mine) : mine;
}

std::vector<double> ModelBuilder::sum_over_ranks(const std::vector<double>& mine) const {
  if (!m_->subdomain.split()) return mine;
  // Counts: exact in any order.
  const std::vector<double> all = m_->links->gather_all(mine);  // [rank][k]
  std::vector<double> total(mine.size(), 0.0);
  for (std::size_t at = 0; at < all.size(); ++at) total[at % mine.size()] += all[at];
  return total;
}

bool ModelBuilder::owned(std::ptrdiff_t c) const {
  const int j = m_->grid.j_of(c);
  return j >= m_->subdomain.first_local() && j < m_->subdomain.end_local();
}

// Bands of whole rows, cut at global-sum block edges and balanced by the
// bond count of each row, estimated as its points (a point of the interior
// has its whole family; the few by a free surface change the balance
// little).  The grid holds two horizons of ghost rows on either side.
Subdomain ModelBuilder::split_rows(int nx, int ny, int radius, Vec2 origin, double dx) const {
  Subdomain sd;
  sd.end_row = sd.rows = sd.total_rows = ny;
  if (!m_->links || m_->links->count == 1) return sd;
  const RankLinks& l = *m_->links;
  std::vector<double> weight(static_cast<std::size_t>(ny), 0.0);
  for (int j = 0; j < ny; ++j) {
    // The fictitious rows beyond an edge hold about what the edge row holds.
    const int jb = std::clamp(j, layers_.bottom, layers_.bottom + body_ny_ - 1);
    int points = 0;
    for (int i = body_i0_; i < body_i0_ + body_nx_; ++i) {
      points += m_->body.contains({origin.x + i * dx, origin.y + jb * dx});
    }
    weight[static_cast<std::size_t>(j)] = points + (points > 0 ? layers_.left + layers_.right : 0);
  }
  const std::vector<int> cuts = balanced_row_cuts(weight, l.count, kRowsPerSumBlock, radius);
  if (cuts.empty()) {
    scene_.section("lattice").fail(
        "spacing", "the lattice has " + std::to_string(ny) + " rows, too few for " + std::to_string(l.count) +
                       " ranks of at least one horizon (" + std::to_string(radius) + " rows) and " +
                       std::to_string(kRowsPerSumBlock) + "-row blocks each; run fewer ranks or refine the lattice");
  }
  (void)nx;
  sd.rank = l.rank;
  sd.ranks = l.count;
  sd.first_row = cuts[static_cast<std::size_t>(l.rank)];
  sd.end_row = cuts[static_cast<std::size_t>(l.rank) + 1];
  sd.row0 = std::max(0, sd.first_row - 2 * radius);
  sd.rows = std::min(ny, sd.end_row + 2 * radius) - sd.row0;
  sd.halo = radius;
  return sd;
}

// The moment correction's fallback points of the whole lattice, and the
// worst of them, from the points each rank owns (its ghost points' families
// may be cut by the grid's edge).
void ModelBuilder::gather_fallbacks(Vec2& worst_at) {
  const RankLinks& l = *m_->links;
  std::int64_t mine = 0;
  for (auto c : m_->points) mine += owned(c) && !factors_.fallback.empty() && factors_.fallback[c];
  factors_.fallback_points = static_cast<std::size_t>(l.sum_all(mine));
  const bool have = mine > 0 && owned(factors_.worst_cell);
  const std::vector<double> all =
      l.gather_all({have ? factors_.worst_residual : -1.0, worst_at.x, worst_at.y});  // [rank][3]
  std::size_t best = 0;
  for (std::size_t r = 1; r < all.size() / 3; ++r) {
    if (all[3 * r] > all[3 * best]) best = r;
  }
  factors_.worst_residual = all[3 * best];
  worst_at = {all[3 * best + 1], all[3 * best + 2]};
}

// The ghost rows served the set-up (families, classes, corrections and
// coefficients of the owned points' bonds); from here on the rank computes
// its own rows only: their segments, points, boundary cells and bonds.
void ModelBuilder::keep_owned_rows() {
  BondSystem& B = m_->bonds;
  const int lo = m_->subdomain.first_local(), hi = m_->subdomain.end_local();
  const auto ghost = [&](const Segment& s) { return s.row < lo || s.row >= hi; };
  // The per-segment critical floors and near-critical counts follow their
  // segments (bond_system.hpp: indexed by the segment's place).
  if (!B.coef.critical_floor.empty()) {
    const std::size_t n = static_cast<std::size_t>(B.stencil.size());
    std::size_t kept = 0;
    for (std::size_t q = 0; q < B.segments.size(); ++q) {
      if (ghost(B.segments[q])) continue;
      std::copy_n(B.coef.critical_floor.begin() + q * n, n, B.coef.critical_floor.begin() + kept * n);
      B.near_critical[kept] = B.near_critical[q];
      ++kept;
    }
    B.coef.critical_floor.resize(kept * n);
    B.near_critical.resize(kept);
  }
  std::erase_if(B.segments, ghost);
  std::erase_if(m_->points, [&](std::ptrdiff_t c) { return !owned(c); });
  for (auto& b : m_->boundaries) std::erase_if(b.cells, [&](std::ptrdiff_t c) { return !owned(c); });
  const Stencil& st = B.stencil;
  std::size_t bonds = 0;
  for (auto k : m_->points) {
    for (int o = 0; o < st.size(); ++o) bonds += bond_exists(*m_, k, o) && !is_cracked(k, o);
  }
  B.bond_count = bonds;
}

}  // namespace pdsim
