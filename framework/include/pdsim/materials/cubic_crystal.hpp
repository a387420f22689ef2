#pragma once
// What both cubic models share (theory.md §2, 6): the crystal's constants, its
// grains' orientations and the directional fracture energy.
#include <vector>

#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/materials/material_keys.hpp"

namespace pdsim {

struct CubicCrystal {
  double C11 = 0, C12 = 0, C44 = 0;
  Plane plane = Plane::Stress;
  ReducedStiffness Q;
  FractureParameters fracture;
  std::vector<double> gamma;  // orientation per grain, radians

  static CubicCrystal from(const Params& material, const SceneContext& scene);
  double zener() const { return zener_ratio(C11, C12, C44); }
  // nu of plane-strain Gc (eq. 27): the in-plane Poisson ratio C12 / (C11 + C12).
  double in_plane_poisson() const { return C12 / (C11 + C12); }
  // Gc(psi) = K_Ic^2 / E(psi) (plane stress), K_Ic^2 (1 - nu^2) / E(psi) (plane strain).
  double gc(double psi) const;
  Stiffness stiffness(int grain) const { return rotate_cubic(Q, gamma.at(grain)); }
};

// Cross-grain constants (theory.md §3.2, errata E7): the harmonic mean of the two
// grains' directional values.
inline double harmonic_mean(double a, double b) {
  return 2.0 / (1.0 / a + 1.0 / b);
}

}  // namespace pdsim
