#pragma once
// The family of a lattice point as a stencil of integer offsets shared by all
// points: the geometry of a bond belongs to
// its offset.  Structure of arrays, so kernels read one contiguous array per
// quantity.
#include <cstddef>
#include <vector>

namespace pdsim {

class Grid;

struct Stencil {
  int size() const { return static_cast<int>(di.size()); }
  std::vector<int> di, dj;
  std::vector<std::ptrdiff_t> lin;  // di + dj * stride
  std::vector<double> xi_x, xi_y;   // bond vector xi = x_j - x_k
  std::vector<double> length, inv_length;
  std::vector<double> nx, ny;  // xi / |xi|
  std::vector<double> phi;     // atan2(xi_y, xi_x)
  // Angular basis of the moment correction (theory.md §5.2), from n alone so
  // that an offset and its opposite get bitwise the same values (period pi):
  // cos 2phi, sin 2phi, cos 4phi, sin 4phi.
  std::vector<double> cos2, sin2, cos4, sin4;
  std::vector<double> volume_factor;  // nu (theory.md §4)
  std::vector<double> weight;         // w = nu * V_j
  std::vector<int> opposite;          // index of -xi
  std::vector<int> canonical;         // o or opposite[o]: the one with dj > 0 (or dj == 0, di > 0)
  int radius = 0;                     // max |di|, |dj|
  double horizon = 0.0;
  double cell_volume = 0.0;  // dx^2 h
  double weight_sum = 0.0;   // sum of w over the full stencil
};

class VolumeCorrection;

// Offsets with |xi| <= family radius and a positive volume factor, in a fixed
// order (rows of dj, then di).  The pad of the grid must be >= radius.
Stencil make_stencil(double dx, double horizon, double thickness, const VolumeCorrection& volume);

}  // namespace pdsim
