// Kernels of the ordinary state-based models (theory.md §3.1, §3.2).  With
// the stored weights g = Gd w / |xi| and k = b' w / |xi| (bond_system.hpp)
// and the constants D = d delta, A = 2 a d delta, B = 4 delta:
//   dilatation  theta_k = D sum_j g Lambda (|y| - |xi|)
//   force       f_k    += [A g Lambda (theta_k + theta_j) + B k (|y| - |xi|)] y / |y|
//   energy      W_k     = a theta_k^2 + delta sum_j k (|y| - |xi|)^2
// and their linearisations (s = n.eta / |xi|, e = n, Lambda = 1), each a
// per-bond term run by the shared traversals (bond_traversal.hpp).
//
// With the moment correction (theory.md §5.2) g = h_k(phi) w / |xi| is the
// point's own dilatation weight and the force's dilatation term is
//   A (w / |xi|) Lambda (h_k(phi) theta_k + h_j(phi) theta_j),
// evaluated from the per-point products theta (e0, e1, e2) (fields.htheta)
// and the offset's cos 2phi, sin 2phi.  In a deep segment every neighbour
// has the point's own weights, so h_j = h_k and the symmetric form above is
// exact: only shallow segments take the two-sided form.
#include <algorithm>
#include <array>
#include <cmath>

#include "pdsim/kernels/bond_traversal.hpp"
#include "pdsim/materials/bond_model.hpp"

namespace pdsim {

using namespace kernels;

namespace {

struct Constants {
  double D;  // d delta
  double A;  // 2 a d delta
  double B;  // 4 delta
};

// theta (e0, e1, e2) of point c: the moment correction's h_k theta_k as
// coefficients of (1, cos 2phi, sin 2phi).
void weigh_dilatation(const FieldView& f, const PointWeights& w, std::ptrdiff_t c) {
  const double th = f.theta[c];
  for (int q = 0; q < 3; ++q) f.htheta[q][c] = th * w.h[q][c];
}

// What a term needs of the deformed bond: nothing when linearised.
template <bool Linear, class Bond>
[[gnu::always_inline]] inline auto bond_state(const Bond& b, int i) {
  if constexpr (Linear)
    return NoState{};
  else
    return kinematics(b, i);
}

// Dilatation of point k: theta_k = D sum_j g Lambda (|y| - |xi|), with
// Lambda = (|xi|^2 + xi.eta) / (|xi| |y|) the cosine between xi and y (paper
// eq. 7 with the lost dot product, theory.md §13, erratum E6), or its
// linearisation D sum_j g n . eta.
template <bool Linear>
struct Dilatation {
  static constexpr int kSums = 1;
  static constexpr unsigned kReads = channel_bit(Channel::Dilatation);
  FieldView f;
  const PointWeights& weights;
  double D;
  template <class Bond>
  [[gnu::always_inline]] auto state(const Bond& b, int i) const {
    return bond_state<Linear>(b, i);
  }
  template <class Bond, class Kin>
  [[gnu::always_inline]] std::array<double, 1> operator()(const Bond& b, int i, Kin k) const {
    const double g = b.template ch<Channel::Dilatation>(i);
    if constexpr (Linear)
      return {g * linear_extension(b, i)};
    else
      return {g * (b.g.len * b.g.len + k.dot) * k.inv_y * b.g.il * k.ext};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 1>& s) const {
    f.theta[cell] = D * s[0];
    if (f.htheta[0]) weigh_dilatation(f, weights, cell);
  }
};

// The dilatation part of a bond's force is A * coef * ... * sum: the
// symmetric form coef = g, sum = theta_k + theta_j, or (TwoSided, the moment
// correction away from a deep segment) coef = w / |xi|, sum = h_k theta_k +
// h_j theta_j from fields.htheta, with the offset's cos 2phi and sin 2phi.
struct DilatationFactors {
  double coef, sum;
};
// What the two-sided form needs of the offset: w / |xi|, cos 2phi, sin 2phi.
struct OffsetTrig {
  double w_il = 0.0, cos2 = 0.0, sin2 = 0.0;
};
template <bool TwoSided, class Bond>
[[gnu::always_inline]] inline DilatationFactors dilatation_factors(const FieldView& f, const Bond& b, int i,
                                                                   const OffsetTrig& t) {
  if constexpr (TwoSided) {
    double* const* H = f.htheta;
    return {t.w_il, (H[0][b.k(i)] + H[0][b.j(i)]) + (H[1][b.k(i)] + H[1][b.j(i)]) * t.cos2 +
                        (H[2][b.k(i)] + H[2][b.j(i)]) * t.sin2};
  } else {
    (void)t;
    return {b.template ch<Channel::Dilatation>(i), f.theta[b.k(i)] + f.theta[b.j(i)]};
  }
}

// f_k += [A g Lambda (theta_k + theta_j) + B k (|y| - |xi|)] y / |y|, or its
// linearisation; the nonlinear force carries the damage test.
template <bool Linear, bool Moment>
struct Force {
  static constexpr int kSums = 2;
  using Breaks = std::conditional_t<Linear, void, ExtensionBeyondCritical>;
  FieldView f;
  const Stencil& st;
  Constants c;
  // Per offset (bond_traversal.hpp, prepare_offset): A / |xi|, |xi|^2 and
  // the two-sided form's factors; in a deep segment also the products of
  // the offset's channels that lead the force's two terms, A g / |xi| (A g
  // linearised) and B k: the same roundings as per bond, the products being
  // the first ones made.
  double A_il = 0.0, len2 = 0.0, Ag = 0.0, Bk = 0.0;
  OffsetTrig trig;
  template <class Bond>
  void at_offset(const Bond& b) {
    const BondGeometry& g = b.g;
    A_il = c.A * g.il;
    len2 = g.len * g.len;
    trig = {g.w * g.il, st.cos2[g.o], st.sin2[g.o]};
    if constexpr (Bond::kDeep) {
      Ag = (Linear ? c.A : A_il) * b.template ch<Channel::Dilatation>(0);
      Bk = c.B * b.template ch<Channel::Stiffness>(0);
    }
  }
  template <class Bond>
  [[gnu::always_inline]] auto state(const Bond& b, int i) const {
    return bond_state<Linear>(b, i);
  }
  template <class Bond, class Kin>
  [[gnu::always_inline]] std::array<double, 2> operator()(const Bond& b, int i, Kin k) const {
    const DilatationFactors dil = dilatation_factors < Moment && !Bond::kDeep > (f, b, i, trig);
    if constexpr (Bond::kDeep) {
      if constexpr (Linear) {
        const double t = Ag * dil.sum + Bk * linear_extension(b, i);
        return {t * b.g.nx, t * b.g.ny};
      } else {
        const double t = (Ag * (len2 + k.dot) * k.inv_y * dil.sum + Bk * k.ext) * k.inv_y;
        return {t * k.yx, t * k.yy};
      }
    } else {
      const double kb = b.template ch<Channel::Stiffness>(i);
      if constexpr (Linear) {
        const double t = c.A * dil.coef * dil.sum + c.B * kb * linear_extension(b, i);
        return {t * b.g.nx, t * b.g.ny};
      } else {
        const double t = (A_il * dil.coef * (len2 + k.dot) * k.inv_y * dil.sum + c.B * kb * k.ext) * k.inv_y;
        return {t * k.yx, t * k.yy};
      }
    }
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 2>& s) const { write_force(f, cell, s); }
};

// W_k = a theta_k^2 + delta sum_j k (|y| - |xi|)^2; with the moment
// correction the bond energy of point k alone (bond.own, theory.md §5.2).
struct Energy {
  static constexpr int kSums = 1;
  static constexpr bool kEndWeights = true;
  FieldView f;
  double a_coef, delta;
  double* W;
  template <class Bond>
  BondKinematics state(const Bond& b, int i) const {
    return kinematics(b, i);
  }
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 1> operator()(const Bond& b, int i, BondKinematics k) const {
    return {b.own(i, b.template ch<Channel::Stiffness>(i)) * k.ext * k.ext};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 1>& s) const {
    const double th = f.theta[cell];
    W[cell] = a_coef * th * th + delta * s[0];
  }
};

// Gershgorin rows of K = -df/du (theory.md §7).  Pass 0: T_k, the absolute
// column sum of d theta_k / du.  With the moment correction the dilatation
// term of the force is A (w/|xi|) (h_k theta_k + h_j theta_j): pass 0 stores
// max|h_k| T_k, an upper bound of |h_k(phi)| T_k.
struct RowsDilatation {
  static constexpr int kSums = 1;
  const PointWeights& weights;
  Constants c;
  double* T;
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 1> operator()(const Bond& b, int i, NoState) const {
    const double an = std::abs(b.g.nx) + std::abs(b.g.ny);
    return {2.0 * c.D * b.template ch<Channel::Dilatation>(i) * an};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 1>& s) const {
    T[cell] = weights.has_dilatation() ? s[0] * weights.h_bound(cell) : s[0];
  }
};

// Pass 1: the row bound
//   sum_j [ 2 B k |n_a| (|n_x| + |n_y|) + |A| g |n_a| (T_k + T_j) ]
// and the diagonal B sum k n_a^2 + A D (S_a^2 + sum g^2 n_a^2), S_a = sum g n_a,
// where with the moment correction the diagonal sees j's own weight.
struct Rows {
  static constexpr int kSums = 8;
  const PointWeights& weights;
  const Stencil& st;
  Constants c;
  const double* T;
  double* bound;
  double* diag_x;
  double* diag_y;
  template <class Bond>
  [[gnu::always_inline]] std::array<double, 8> operator()(const Bond& b, int i, NoState) const {
    const bool moment = weights.has_dilatation();
    const double nx = b.g.nx, ny = b.g.ny;
    const double anx = std::abs(nx), any = std::abs(ny), an = anx + any;
    const double g = b.template ch<Channel::Dilatation>(i), kb = c.B * b.template ch<Channel::Stiffness>(i);
    const double wl = b.g.w * b.g.il;
    const double gdil = moment ? wl : g;
    const double gj = moment ? wl * weights.h_at(b.j(i), st, b.g.o) : g;
    const double dil = std::abs(c.A) * gdil * (T[b.k(i)] + T[b.j(i)]);
    return {2.0 * kb * anx * an + dil * anx,
            2.0 * kb * any * an + dil * any,
            kb * nx * nx,
            kb * ny * ny,
            g * nx,
            g * ny,
            gj * gj * nx * nx,
            gj * gj * ny * ny};
  }
  void finish(std::ptrdiff_t cell, const std::array<double, 8>& s) const {
    bound[cell] = std::max(s[0], s[1]);
    diag_x[cell] = s[2] + c.A * c.D * (s[4] * s[4] + s[6]);
    diag_y[cell] = s[3] + c.A * c.D * (s[5] * s[5] + s[7]);
  }
};

template <bool Linear>
void run_force(const KernelArgs& a, Block block, Constants c) {
  if (a.fields.htheta[0])
    return for_bonds(a, block, Force<Linear, true>{a.fields, a.bonds.stencil, c, 0.0, 0.0, 0.0, 0.0, {}});
  for_bonds(a, block, Force<Linear, false>{a.fields, a.bonds.stencil, c, 0.0, 0.0, 0.0, 0.0, {}});
}

}  // namespace

ChannelSet StateBasedMaterial::channels() const {
  return {Channel::Stiffness, Channel::Dilatation};
}

void StateBasedMaterial::precompute(const KernelArgs& a, Block block) const {
  for_bonds(a, block, Dilatation<false>{a.fields, a.bonds.weights, d_ * delta_});
}

void StateBasedMaterial::force(const KernelArgs& a, Block block) const {
  run_force<false>(a, block, {d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_});
}

void StateBasedMaterial::linear_precompute(const KernelArgs& a, Block block) const {
  for_bonds(a, block, Dilatation<true>{a.fields, a.bonds.weights, d_ * delta_});
}

void StateBasedMaterial::linear_force(const KernelArgs& a, Block block) const {
  run_force<true>(a, block, {d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_});
}

void StateBasedMaterial::energy_density(const KernelArgs& a, Block block, double* W) const {
  for_bonds(a, block, Energy{a.fields, a_, delta_, W});
}

void StateBasedMaterial::stiffness_rows(const KernelArgs& a, Block block, int pass, double* scratch, double* bound,
                                        double* diag_x, double* diag_y) const {
  const Constants c{d_ * delta_, 2.0 * a_ * d_ * delta_, 4.0 * delta_};
  if (pass == 0) return for_bonds(a, block, RowsDilatation{a.bonds.weights, c, scratch});
  for_bonds(a, block, Rows{a.bonds.weights, a.bonds.stencil, c, scratch, bound, diag_x, diag_y});
}

}  // namespace pdsim
