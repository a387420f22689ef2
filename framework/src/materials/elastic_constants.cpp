#include "pdsim/materials/elastic_constants.hpp"

#include <cmath>

namespace pdsim {

ReducedStiffness isotropic_stiffness(double E, double nu, Plane plane) {
  ReducedStiffness q;
  if (plane == Plane::Stress) {
    q.Q11 = E / (1.0 - nu * nu);
    q.Q12 = nu * E / (1.0 - nu * nu);
  } else {
    const double f = E / ((1.0 + nu) * (1.0 - 2.0 * nu));
    q.Q11 = f * (1.0 - nu);
    q.Q12 = f * nu;
  }
  q.Q66 = E / (2.0 * (1.0 + nu));
  return q;
}

ReducedStiffness cubic_stiffness(double C11, double C12, double C44, Plane plane) {
  ReducedStiffness q;
  if (plane == Plane::Stress) {
    q.Q11 = C11 - C12 * C12 / C11;
    q.Q12 = C12 - C12 * C12 / C11;
  } else {
    q.Q11 = C11;
    q.Q12 = C12;
  }
  q.Q66 = C44;
  return q;
}

Stiffness rotate_cubic(const ReducedStiffness& q, double gamma) {
  const double mu = q.Q11 - q.Q12 - 2.0 * q.Q66;
  const double s2 = std::sin(2.0 * gamma) * std::sin(2.0 * gamma);
  Stiffness r;
  r.R11 = r.R22 = q.Q11 - mu * s2 / 2.0;
  r.R12 = q.Q12 + mu * s2 / 2.0;
  r.R66 = q.Q66 + mu * s2 / 2.0;
  r.R16 = mu * std::sin(4.0 * gamma) / 4.0;
  r.R26 = -r.R16;
  return r;
}

double cubic_directional_modulus(double C11, double C12, double C44, double psi) {
  const double D = C11 * C11 + C11 * C12 - 2.0 * C12 * C12;
  const double s11 = (C11 + C12) / D, s12 = -C12 / D, s44 = 1.0 / C44;
  return 1.0 / (s11 + (2.0 * s12 - 2.0 * s11 + s44) * cubic_factor(psi));
}

double cubic_factor(double psi) {
  // sin^2 cos^2 = sin^2(2 psi) / 4: one trigonometric call, the same value for
  // psi and psi + pi/2 up to rounding of the argument.
  const double s = std::sin(2.0 * psi);
  return 0.25 * s * s;
}

}  // namespace pdsim
