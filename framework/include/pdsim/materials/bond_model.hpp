#pragma once
// Framework bases for the two families of material models.  They own the
// kernels (theory.md §3); a plugin derives from one and supplies constants: the
// bond constant per direction and grain, the critical stretch, the energy
// terms and the continuum stiffness.
#include "pdsim/interfaces/material.hpp"

namespace pdsim {

// Bond-based (PMB) models, theory.md §3.3 and §3.4:
//   f_kj = w c' s e,   W_k = 1/4 sum_j c' w s^2 |xi|
// with c' the corrected bond constant (cb = c' w is stored per bond).
class BondBasedMaterial : public Material {
 public:
  ChannelSet channels() const override;
  void precompute(const KernelArgs&, Block) const override {}
  void force(const KernelArgs& args, Block block) const override;
  void linear_precompute(const KernelArgs&, Block) const override {}
  void linear_force(const KernelArgs& args, Block block) const override;
  void energy_density(const KernelArgs& args, Block block, double* W) const override;
  void stiffness_rows(const KernelArgs& args, Block block, int pass, double* scratch, double* bound, double* diag_x,
                      double* diag_y) const override;
};

// Ordinary state-based models, theory.md §3.1 and §3.2:
//   theta_k = d delta sum_j Gd w Lambda s
//   f_kj    = w [ 2 a d delta / |xi| Lambda Gd (theta_k + theta_j) + 4 delta b' s ] e
//   W_k     = a theta_k^2 + delta sum_j b' w (|y| - |xi|)^2 / |xi|
class StateBasedMaterial : public Material {
 public:
  ChannelSet channels() const override;
  double dilatation_constant() const override { return d_ * delta_; }
  void precompute(const KernelArgs& args, Block block) const override;
  void force(const KernelArgs& args, Block block) const override;
  void linear_precompute(const KernelArgs& args, Block block) const override;
  void linear_force(const KernelArgs& args, Block block) const override;
  void energy_density(const KernelArgs& args, Block block, double* W) const override;
  void stiffness_rows(const KernelArgs& args, Block block, int pass, double* scratch, double* bound, double* diag_x,
                      double* diag_y) const override;

  double a() const { return a_; }
  double d() const { return d_; }
  double delta() const { return delta_; }

 protected:
  // The derived model sets its constants once (theory.md §3.1 / §3.2).
  void set_state_constants(double a, double d, double delta) {
    a_ = a;
    d_ = d;
    delta_ = delta;
  }

 private:
  double a_ = 0.0, d_ = 0.0, delta_ = 0.0;
};

}  // namespace pdsim
