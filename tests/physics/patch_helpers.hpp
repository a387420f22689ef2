#pragma once
// Homogeneous strain fields for patch tests, and the continuum energy
// 1/2 eps . R . eps they must reproduce (theory.md §2, Voigt with engineering shear).
#include <algorithm>
#include <cmath>
#include <vector>

#include "pdsim/interfaces/material.hpp"
#include "pdsim/model/model.hpp"

namespace pdsim::test {

struct Strain {
  double e11, e22, g12;  // g12: engineering shear
};

inline double continuum_energy(const Stiffness& R, const Strain& e) {
  const double v[3] = {e.e11, e.e22, e.g12};
  const double M[3][3] = {{R.R11, R.R12, R.R16}, {R.R12, R.R22, R.R26}, {R.R16, R.R26, R.R66}};
  double w = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) w += 0.5 * v[i] * M[i][j] * v[j];
  }
  return w;
}

// u = eps . (x - centre) on every point of the model.
inline void apply_strain(Model& m, const Strain& e, Vec2 centre) {
  for (auto c : m.points) {
    const Vec2 x = m.grid.position(c) - centre;
    m.fields.ux[c] = e.e11 * x.x + 0.5 * e.g12 * x.y;
    m.fields.uy[c] = 0.5 * e.g12 * x.x + e.e22 * x.y;
  }
}

// Points whose whole neighbourhood within `reach` cells is complete.
inline std::vector<std::ptrdiff_t> interior_points(const Model& m, int reach) {
  std::vector<std::ptrdiff_t> out;
  for (auto c : m.points) {
    const int i = m.grid.i_of(c), j = m.grid.j_of(c);
    bool ok = true;
    // `reach` may exceed the ghost pad, so test the cell range before the kind.
    for (int dj = -reach; dj <= reach && ok; ++dj) {
      for (int di = -reach; di <= reach && ok; ++di) {
        ok = m.grid.inside(i + di, j + dj) && m.grid.exists(m.grid.index(i + di, j + dj));
      }
    }
    if (ok) out.push_back(c);
  }
  return out;
}

// The largest force on the given points over the largest on any point, for
// the linear field eps . (x - centre): 0 where the model is in equilibrium.
inline double interior_force_ratio(Model& m, const std::vector<std::ptrdiff_t>& interior, const Strain& e,
                                   Vec2 centre) {
  apply_strain(m, e, centre);
  m.internal_force(false);
  double fmax = 0.0, fin = 0.0;
  for (auto c : m.points) fmax = std::max(fmax, std::hypot(m.fields.fx[c], m.fields.fy[c]));
  for (auto c : interior) fin = std::max(fin, std::hypot(m.fields.fx[c], m.fields.fy[c]));
  return fmax > 0.0 ? fin / fmax : 1.0;
}

inline std::vector<Strain> patch_strains(double z) {
  return {{z, 0, 0}, {0, z, 0}, {0, 0, z}, {z, z, 0}, {0.37 * z, -0.81 * z, 0.53 * z}};
}

}  // namespace pdsim::test

namespace pdsim::test {

// The model's own continuum energy density for a homogeneous strain: the
// integral of its energy functional over a full disc (theory.md §3), by the
// trapezoidal rule on the angle, which is exact for the trigonometric
// polynomials involved.  State-based: a tr(eps)^2 + (h delta^4 / 3) int b(phi) (n.eps.n)^2;
// bond-based: (h delta^3 / 12) int c(phi) (n.eps.n)^2.
inline double continuum_pd_energy(const Material& mat, const Strain& e, double h, double delta, double a,
                                  int grain = 0) {
  constexpr int kPoints = 1440;
  const double ones[8] = {1, 1, 1, 1, 1, 1, 1, 1};  // every energy term uncorrected
  double integral = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double phi = 2.0 * 3.14159265358979323846 * i / kPoints;
    const double nx = std::cos(phi), ny = std::sin(phi);
    const double s = e.e11 * nx * nx + e.e22 * ny * ny + e.g12 * nx * ny;
    integral += mat.bond_constant(phi, delta, grain, grain, ones) * s * s;
  }
  integral *= 2.0 * 3.14159265358979323846 / kPoints;
  if (mat.uses_dilatation()) {
    const double tr = e.e11 + e.e22;
    return a * tr * tr + h * std::pow(delta, 4) / 3.0 * integral;
  }
  return h * std::pow(delta, 3) / 12.0 * integral;
}

}  // namespace pdsim::test
