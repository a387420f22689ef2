#pragma once
// Volume and surface correction plugins (theory.md §4 and §5).
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "pdsim/geometry/visibility.hpp"
#include "pdsim/interfaces/material.hpp"
#include "pdsim/lattice/bond_system.hpp"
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
  const std::vector<int>* grain;           // per cell, or null for one grain
  const std::vector<double>& orientation;  // radians, per grain
  const std::vector<EnergyTerm>& terms;
  bool dilatation = false;
  double dilatation_constant = 0.0;  // d * delta
  double horizon = 0.0;
  double thickness = 0.0;
  // The material's bond constant (Material::bond_constant) with per-term
  // factors G: beta of a bond at global angle phi and length r between
  // grains gk and gj.
  std::function<double(double phi, double r, int gk, int gj, std::span<const double> G)> bond_constant;
  // Cells with a bond cut by a pre-crack (null: none), and the test of one
  // bond of such a cell; cut bonds are not in the initial family.
  const std::vector<unsigned char>* cut = nullptr;
  std::function<bool(std::ptrdiff_t cell, int offset)> is_cut;
  // Bonds that the visibility rule removes (theory.md §4; null: none): they
  // never existed, so no correction sees them.
  const HiddenBonds* hidden = nullptr;
  // Whether bond (k, o) exists and is alive at t = 0.
  bool in_family(std::ptrdiff_t k, int o) const {
    return grid.exists(k + stencil.lin[o]) && !(hidden && hidden->hidden(k, o)) && !(cut && (*cut)[k] && is_cut(k, o));
  }
  // Whether bond (k, o) exists (pre-cracked bonds included).
  bool exists(std::ptrdiff_t k, int o) const {
    return grid.exists(k + stencil.lin[o]) && !(hidden && hidden->hidden(k, o));
  }
};

// Per-point factors for the loadings alpha = x, y.  Empty vectors mean 1.
// A correction gives either these (the energy method, theory.md §5.1) or
// per-point angular weights (the moment correction, theory.md §5.2).
struct PointFactors {
  std::vector<double> dilatation[2];          // D_alpha, per cell
  std::vector<std::vector<double>> terms[2];  // S_alpha of term t, per cell
  PointWeights weights;
  // Points whose weights fell back to the scalar rule, and the worst of
  // them: the largest relative moment residual, at that cell.
  std::vector<unsigned char> fallback;  // per cell, 1 where the scalar rule was taken
  std::size_t fallback_points = 0;
  double worst_residual = 0.0;
  std::ptrdiff_t worst_cell = -1;
  bool identity() const { return dilatation[0].empty() && terms[0].empty() && weights.empty(); }
};

class SurfaceCorrection : public PluginObject {
 public:
  virtual PointFactors compute(const CorrectionInput& input) const = 0;
};

// theory.md §5.1: the factor of a bond from its two points' factors, averaged, then
// combined over the directions on an ellipse:
//   G = [ (n_x / gbar_x)^2 + (n_y / gbar_y)^2 ]^(-1/2)
double bond_correction(double gx_k, double gy_k, double gx_j, double gy_j, double nx, double ny);

}  // namespace pdsim
