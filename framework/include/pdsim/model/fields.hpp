#pragma once
// Per-point fields, structure of arrays over the padded grid.  Only what the
// scene needs is allocated (model only what a scene needs):
// velocities for dynamics, the dilatation for state-based models, body forces
// when a traction acts.
#include <cstddef>
#include <vector>

namespace pdsim {

struct Fields {
  std::vector<double> ux, uy;  // displacement
  std::vector<double> vx, vy;  // velocity (dynamics)
  std::vector<double> fx, fy;  // internal force density (per unit volume)
  std::vector<double> theta;   // dilatation (state-based models)
  // theta times the point's dilatation weight coefficients (e0, e1, e2) of
  // the moment correction, theory.md §5.2 (state-based models with it only)
  std::vector<double> htheta[3];
  std::vector<double> bx, by;  // external body force density (tractions)
  std::size_t bytes() const;
};

// Raw pointers for kernels: one bundle per call.
struct FieldView {
  const double* ux = nullptr;
  const double* uy = nullptr;
  double* fx = nullptr;
  double* fy = nullptr;
  double* theta = nullptr;  // written by precompute, read by force
  // written by precompute with the moment correction, read by force; null without it
  double* htheta[3] = {nullptr, nullptr, nullptr};
};

}  // namespace pdsim
