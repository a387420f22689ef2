#pragma once
// Per-bond values of the moment correction's point weights (theory.md §5.2),
// for the kernels that need more than the stored symmetric bond constant.
#include <cstddef>

#include "pdsim/lattice/bond_system.hpp"

namespace pdsim::kernels {

// The stored bond constant carries (g_k + g_j) / 2; the energy of point k
// alone carries g_k: the share of end k is 2 g_k / (g_k + g_j).
inline double end_share(double gk, double gj) {
  return 2.0 * gk / (gk + gj);
}

// The shares of end k for the points of segment s at offset o, written into
// share and returned.
inline const double* own_energy_share(const BondSystem& b, const Segment& s, int o, std::ptrdiff_t lin, double* share) {
  const PointWeights& w = b.weights;
  for (int i = 0; i < s.lanes; ++i) {  // the extra lanes too: the plain loop reads them
    const std::ptrdiff_t k = s.cell0 + i;
    share[i] = end_share(w.g_at(k, b.stencil, o), w.g_at(k + lin, b.stencil, o));
  }
  return share;
}

// The same for one listed bond.
inline double own_energy_share(const BondSystem& b, std::ptrdiff_t k, std::ptrdiff_t j, int o) {
  const PointWeights& w = b.weights;
  return end_share(w.g_at(k, b.stencil, o), w.g_at(j, b.stencil, o));
}

}  // namespace pdsim::kernels
