#pragma once
// The per-bond terms of the bond-based (PMB) models (theory.md §3.3, §3.4),
// each written once and run by both traversals (bond_traversal.hpp).  With
// the stiffness channel c = c' w / |xi| (bond_system.hpp):
//   force      f_k += c (|y| - |xi|) y / |y|            (f = w c' s e)
//   linear     f_k += c (n . eta) n
//   energy     W_k += 1/4 c (|y| - |xi|)^2              (1/4 c' w s^2 |xi|)
//   stiffness  K = -df/du: df_k/du_j = c n n^T = -df_k/du_k
// c' may depend on the bond's direction, length and grains
// (Material::bond_constant): it is folded into the channel at set-up, so a
// length-dependent micromodulus changes no term.
#include <algorithm>
#include <array>
#include <cmath>

#include "pdsim/kernels/bond_traversal.hpp"

namespace pdsim::kernels {

// Nonlinear force, with the damage test.
struct PmbForce {
  static constexpr int kSums = 2;
  using Breaks = ExtensionBeyondCritical;
  static constexpr bool kFlagsBreaks = true;  // bond_traversal.hpp: the form GCC vectorises here
  FieldView f;
  template <class Bond>
  [[gnu::always_inline]] BondKinematics state(const Bond& b, int i) const {
    return kinematics(b, i);
  }
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 2> operator()(const Bond& b, int i, BondKinematics k) const {
    const double t = b.template ch<Channel::Stiffness>(i) * k.ext * k.inv_y;
    return {t * k.yx, t * k.yy};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 2>& s) const { write_force(f, cell, s); }
};

// Linearised force: s = n . eta / |xi|, e = n.
struct PmbLinearForce {
  static constexpr int kSums = 2;
  FieldView f;
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 2> operator()(const Bond& b, int i, NoState) const {
    const double t = b.template ch<Channel::Stiffness>(i) * linear_extension(b, i);
    return {t * b.g.nx, t * b.g.ny};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 2>& s) const { write_force(f, cell, s); }
};

// Strain energy density of point k.  With the moment correction the stored
// constant carries (g_k + g_j) / 2 and the energy of point k alone g_k
// (theory.md §5.2): the bond's own part.
struct PmbEnergy {
  static constexpr int kSums = 1;
  static constexpr bool kEndWeights = true;
  FieldView f;
  double* W;
  template <class Bond>
  [[gnu::always_inline]] BondKinematics state(const Bond& b, int i) const {
    return kinematics(b, i);
  }
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 1> operator()(const Bond& b, int i, BondKinematics k) const {
    return {0.25 * b.own(i, b.template ch<Channel::Stiffness>(i)) * k.ext * k.ext};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 1>& s) const { W[cell] = s[0]; }
};

// Gershgorin row bound and diagonal of the linear stiffness (theory.md §7).
struct PmbStiffnessRow {
  static constexpr int kSums = 4;
  double* bound;
  double* diag_x;
  double* diag_y;
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 4> operator()(const Bond& b, int i, NoState) const {
    const double k = b.template ch<Channel::Stiffness>(i), nx = b.g.nx, ny = b.g.ny;
    const double an = std::abs(nx) + std::abs(ny);
    return {2.0 * k * std::abs(nx) * an, 2.0 * k * std::abs(ny) * an, k * nx * nx, k * ny * ny};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 4>& s) const {
    bound[cell] = std::max(s[0], s[1]);
    diag_x[cell] = s[2];
    diag_y[cell] = s[3];
  }
};

}  // namespace pdsim::kernels
