#pragma once
// Volume and surface correction plugins (SPEC 4 and 5).
#include <vector>

#include "pdsim/interfaces/material.hpp"
#include "pdsim/lattice/grid.hpp"
#include "pdsim/lattice/stencil.hpp"

namespace pdsim {

class VolumeCorrection : public PluginObject {
 public:
  // Largest bond length of a family.
  virtual double family_radius(double dx, double horizon) const = 0;
  // nu(|xi|): the share of the neighbour's cell inside the horizon.
  virtual double factor(double length, double dx, double horizon) const = 0;
};

struct CorrectionInput {
  const Grid& grid;
  const Stencil& stencil;
  const std::vector<int>* grain;            // per cell, or null for one grain
  const std::vector<double>& orientation;   // radians, per grain
  const std::vector<EnergyTerm>& terms;
  bool dilatation = false;
  double dilatation_constant = 0.0;         // d * delta
  double horizon = 0.0;
  double thickness = 0.0;
};

// Per-point factors for the loadings alpha = x, y.  Empty vectors mean 1.
struct PointFactors {
  std::vector<double> dilatation[2];               // D_alpha, per cell
  std::vector<std::vector<double>> terms[2];       // S_alpha of term t, per cell
  bool identity() const { return dilatation[0].empty() && terms[0].empty(); }
};

class SurfaceCorrection : public PluginObject {
 public:
  virtual PointFactors compute(const CorrectionInput& input) const = 0;
};

// SPEC 5: the factor of a bond from its two points' factors, averaged, then
// combined over the directions on an ellipse:
//   G = [ (n_x / gbar_x)^2 + (n_y / gbar_y)^2 ]^(-1/2)
double bond_correction(double gx_k, double gy_k, double gx_j, double gy_j, double nx, double ny);

}  // namespace pdsim
