#pragma once
// Per-bond kinematics shared by every kernel (theory.md §3.1).
//
// The extension |y| - |xi| is computed in the cancellation-free form
//   (2 xi.eta + eta.eta) / (|xi + eta| + |xi|),   eta = u_j - u_k,
// because subtracting two nearly equal lengths loses all digits at the
// strains of 1e-6 and below that static problems see.  One square root and
// one division serve the extension, 1/|y| and Lambda together.
#include <cmath>

namespace pdsim::kernels {

struct BondKinematics {
  double ext;     // |y| - |xi|
  double yx, yy;  // deformed bond vector y = xi + eta
  double inv_y;   // 1 / |y|
  double dot;     // xi . eta
};

[[gnu::always_inline]] inline BondKinematics bond_kinematics(double xx, double xy, double len, double ex, double ey) {
  const double yx = xx + ex, yy = xy + ey;
  const double yl = std::sqrt(yx * yx + yy * yy);
  const double dot = xx * ex + xy * ey;
  const double sum = yl + len;
  const double q = 1.0 / (yl * sum);
  return {(2.0 * dot + ex * ex + ey * ey) * q * yl, yx, yy, q * sum, dot};
}

}  // namespace pdsim::kernels
