#include "pdsim/lattice/grid.hpp"

namespace pdsim {

Grid::Grid(int nx, int ny, int pad, double dx, Vec2 origin, int row0)
    : nx_(nx), ny_(ny), pad_(pad), row0_(row0), stride_(nx + 2 * pad), dx_(dx), origin_(origin) {
  kind_.assign(static_cast<std::size_t>(stride_) * (ny + 2 * pad), 0);
}

std::vector<std::ptrdiff_t> Grid::points() const {
  std::vector<std::ptrdiff_t> out;
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const auto c = index(i, j);
      if (kind_[c]) out.push_back(c);
    }
  }
  return out;
}

std::size_t Grid::count(PointKind k) const {
  std::size_t n = 0;
  for (auto v : kind_) n += v == static_cast<std::uint8_t>(k);
  return n;
}

}  // namespace pdsim
