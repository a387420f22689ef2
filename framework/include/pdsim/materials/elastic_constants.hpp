#pragma once
// Continuum elastic constants (theory.md §2): reduced in-plane stiffness of
// isotropic and cubic materials, its rotation to the global frame, and the
// directional Young's modulus of a cubic crystal.
#include "pdsim/interfaces/material.hpp"
#include "pdsim/plugin/scene_context.hpp"

namespace pdsim {

struct ReducedStiffness {
  double Q11 = 0, Q12 = 0, Q66 = 0;  // crystal frame, Voigt with engineering shear
};

ReducedStiffness isotropic_stiffness(double E, double nu, Plane plane);
ReducedStiffness cubic_stiffness(double C11, double C12, double C44, Plane plane);
// R(gamma) of theory.md §2 (signs of R16/R26 per errata E1).
Stiffness rotate_cubic(const ReducedStiffness& q, double gamma);
// 1/E(psi) = s11 + (2 s12 - 2 s11 + s44) sin^2 psi cos^2 psi (paper eq. 17).
double cubic_directional_modulus(double C11, double C12, double C44, double psi);
// Zener ratio A = 2 C44 / (C11 - C12).
inline double zener_ratio(double C11, double C12, double C44) {
  return 2.0 * C44 / (C11 - C12);
}
// sin^2(psi) cos^2(psi), the cubic directional factor (pi/2 periodic).
double cubic_factor(double psi);

}  // namespace pdsim
