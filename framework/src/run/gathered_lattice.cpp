#include "pdsim/run/gathered_lattice.hpp"

#include <stdexcept>
#include <string>

namespace pdsim {

GatheredLattice::GatheredLattice(const Model& m) : model_(&m) {
  if (!m.subdomain.split()) return;
  links_ = m.links;
  // The kinds of every cell of the owned rows, row after row: the ranks'
  // owned rows tile the lattice, in rank order.
  const Grid& g = m.grid;
  std::vector<std::uint8_t> kinds;
  kinds.reserve(static_cast<std::size_t>(m.subdomain.end_row - m.subdomain.first_row) *
                static_cast<std::size_t>(g.nx()));
  for (int j = m.subdomain.first_local(); j < m.subdomain.end_local(); ++j) {
    for (int i = 0; i < g.nx(); ++i) kinds.push_back(static_cast<std::uint8_t>(g.kind(g.index(i, j))));
  }
  const std::vector<std::uint8_t> all = links_->gather_to_root(kinds);
  if (!here()) return;
  // Positions are those of one process: the same origin, row 0 the
  // lattice's first (Grid::row0).
  whole_ = Grid(g.nx(), m.subdomain.total_rows, g.pad(), g.dx(), g.origin(), 0);
  if (all.size() != static_cast<std::size_t>(whole_.nx()) * static_cast<std::size_t>(whole_.ny())) {
    throw std::logic_error("GatheredLattice: the ranks' rows do not tile the lattice");
  }
  std::size_t at = 0;
  for (int j = 0; j < whole_.ny(); ++j) {
    for (int i = 0; i < whole_.nx(); ++i) whole_.set_kind(whole_.index(i, j), static_cast<PointKind>(all[at++]));
  }
  points_ = whole_.points();
}

std::vector<std::uint8_t> GatheredLattice::gather(const std::vector<std::uint8_t>& mine, std::size_t per_point) const {
  std::vector<std::uint8_t> all = links_->gather_to_root(mine);
  if (here() && all.size() != points_.size() * per_point) {
    throw std::logic_error("GatheredLattice: " + std::to_string(all.size() / per_point) + " points gathered, " +
                           std::to_string(points_.size()) + " expected");
  }
  return all;
}

}  // namespace pdsim
