#pragma once
// The two traversals of a material's bonds, written once and templated on a
// bond term (bond_terms.hpp): the stencil segments (vectorised, the fast
// path) and the explicit neighbour list (irregular point sets, and the check
// of the stencil path).  A term says what one bond adds to the sums of its
// point k; the traversal supplies the bond, gates it by its alive state,
// runs the damage test of force terms, and hands each point's sums to the
// term's finish.  Both traversals visit the bonds of a point in stencil
// order, so each point's sums do not depend on the thread count.
//
// A term T provides
//   static constexpr int kSums;             per-point sums it accumulates
//   std::array<double, kSums> operator()(const Bond&, const State&) const;
//   void finish(std::ptrdiff_t cell, const std::array<double, kSums>&) const;
// and, where it needs them,
//   State state(const Bond&) const;         per-bond kinematics (else NoState)
//   using Breaks = <damage test>;           a force term's damage test (void: none)
//   static constexpr bool kEndWeights;      true when it reads bond.own()
// and is called with a StencilBond or a ListBond, which have one interface:
// geometry g, end points k and j, channels ch<C>() and own(v).
#include <array>
#include <cstddef>
#include <type_traits>

#include "pdsim/interfaces/material.hpp"
#include "pdsim/kernels/bond_loops.hpp"
#include "pdsim/kernels/moment_weights.hpp"

namespace pdsim::kernels {

// The reference bond: xi, |xi|, 1/|xi|, n = xi / |xi|, its weight w = nu V,
// and its stencil offset.
struct BondGeometry {
  double xx, xy, len, il, nx, ny, w;
  int o;
};

inline BondGeometry stencil_geometry(const Stencil& st, int o) {
  return {st.xi_x[o], st.xi_y[o], st.length[o], st.inv_length[o], st.nx[o], st.ny[o], st.weight[o], o};
}

// A listed bond stores xi and |xi| only; n and 1/|xi| are derived per bond.
inline BondGeometry list_geometry(const NeighbourList& l, std::size_t q) {
  const double il = 1.0 / l.length[q];
  return {l.xi_x[q], l.xi_y[q], l.length[q], il, l.xi_x[q] * il, l.xi_y[q] * il, l.weight[q], l.offset[q]};
}

// Bond i of one offset of a stencil segment.
template <bool Deep>
struct StencilBond {
  static constexpr bool kDeep = Deep;  // every neighbour has the point's own weights
  const BondGeometry& g;
  const OffsetCoefs<Deep>& c;
  const double* share;  // per-end weights of end k (null: 1)
  std::ptrdiff_t k, j;
  int i;
  template <Channel C>
  double ch() const {
    return c[C][i];
  }
  // The part of a symmetric bond value v that belongs to end k: with the
  // moment correction's per-end weights v 2 g_k / (g_k + g_j) (theory.md
  // §5.2), else v.  Read only by terms with kEndWeights.
  double own(double v) const { return share ? v * share[i] : v; }
};

// Listed bond q from point k to point j.
struct ListBond {
  static constexpr bool kDeep = false;
  const BondGeometry& g;
  const BondSystem& b;
  std::size_t q;
  std::ptrdiff_t k, j;
  template <Channel C>
  double ch() const {
    return b.list.ch[static_cast<int>(C)][q];
  }
  double own(double v) const { return b.weights.empty() ? v : v * own_energy_share(b, k, j, g.o); }
};

// No per-bond state (terms that need only the reference bond).
struct NoState {};

template <class Term>
inline constexpr bool kTermBreaks = [] {
  if constexpr (requires { typename Term::Breaks; }) return !std::is_void_v<typename Term::Breaks>;
  else return false;
}();

template <class Term>
inline constexpr bool kTermEndWeights = [] {
  if constexpr (requires { Term::kEndWeights; }) return Term::kEndWeights;
  else return false;
}();

template <class Term, class Bond>
concept HasState = requires(const Term& t, const Bond& b) { t.state(b); };

template <class Term, class Bond>
inline auto term_state(const Term& term, const Bond& b) {
  if constexpr (HasState<Term, Bond>) return term.state(b);
  else return NoState{};
}

// One stencil segment: per offset one unit-stride loop over the segment's
// points, which the compiler vectorises.  A force term's damage test costs
// one compare and an OR: breaking is rare, and only then a second loop finds
// which bonds broke (the same arithmetic, so the same bonds:
// -ffp-contract=off).
template <bool Deep, bool Bits, class Term>
void stencil_segment(const KernelArgs& a, const Segment& s, const Term& term) {
  constexpr int N = Term::kSums;
  alignas(64) double acc[N][kMaxSegmentLength] = {};
  alignas(64) double share[kMaxSegmentLength];
  const bool own = kTermEndWeights<Term> && !Deep && !a.bonds.weights.empty();
  const bool damage = kTermBreaks<Term> && Bits && a.damage;
  const Stencil& st = a.bonds.stencil;
  segment_loop<Deep, Bits>(a.bonds, s, a.alive, [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& c, auto tag,
                                                    const unsigned char* on, unsigned char* over, int first,
                                                    int last) -> bool {
    const BondGeometry g = stencil_geometry(st, o);
    const double* sh = own ? own_energy_share(a.bonds, s, o, lin, share) : nullptr;
    const std::ptrdiff_t k0 = s.cell0, j0 = s.cell0 + lin;
    const auto bond = [&](int i) { return StencilBond<Deep>{g, c, sh, k0 + i, j0 + i, i}; };
    const auto alive = [&](int i) { return bond_on<Deep, Bits>(tag, on, c[Channel::Stiffness][i], i); };
    if constexpr (kTermBreaks<Term>) {
      if (damage) {
        using Breaks = typename Term::Breaks;
        int any = 0;
#pragma omp simd reduction(| : any)
        for (int i = first; i < last; ++i) {
          const StencilBond<Deep> b = bond(i);
          const auto kin = term_state(term, b);
          const bool al = alive(i), brk = Breaks{}(b, kin);
          any |= static_cast<int>(al & brk);
          const bool live = al & !brk;
          const std::array<double, N> r = term(b, kin);
          for (int q = 0; q < N; ++q) acc[q][i] += live ? r[q] : 0.0;
        }
        if (!any) return false;
        for (int i = first; i < last; ++i) {
          const StencilBond<Deep> b = bond(i);
          over[i] = alive(i) && Breaks{}(b, term_state(term, b));
        }
        return true;
      }
    }
    (void)over;
#pragma omp simd
    for (int i = first; i < last; ++i) {
      const StencilBond<Deep> b = bond(i);
      const bool live = alive(i);
      const std::array<double, N> r = term(b, term_state(term, b));
      for (int q = 0; q < N; ++q) acc[q][i] += live ? r[q] : 0.0;
    }
    return false;
  });
  for (int i = 0; i < s.length; ++i) {
    std::array<double, N> sums;
    for (int q = 0; q < N; ++q) sums[q] = acc[q][i];
    term.finish(s.cell0 + i, sums);
  }
}

// The listed points [block.begin, block.end), one bond at a time.
template <class Term>
void list_points(const KernelArgs& a, Block block, const Term& term) {
  constexpr int N = Term::kSums;
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    std::array<double, N> acc{};
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const BondGeometry g = list_geometry(l, q);
      const ListBond b{g, a.bonds, q, k, j};
      const auto kin = term_state(term, b);
      if constexpr (kTermBreaks<Term>) {
        if (a.damage && on && typename Term::Breaks{}(b, kin)) {
          a.list_alive[q] = 0;
          on = false;
        }
      }
      const std::array<double, N> r = term(b, kin);
      for (int c = 0; c < N; ++c) acc[c] += on ? r[c] : 0.0;
    });
    term.finish(l.point[p], acc);
  }
}

// Runs a term over the bonds of a block, by the path the bond system uses.
template <class Term>
void for_bonds(const KernelArgs& a, Block block, const Term& term) {
  const BondSystem& b = a.bonds;
  if (b.use_neighbour_list) return list_points(a, block, term);
  for (std::size_t s = block.begin; s < block.end; ++s) {
    dispatch_segment(b, b.segments[s], [&]<bool Deep, bool Bits>(const Segment& seg) {
      stencil_segment<Deep, Bits>(a, seg, term);
    });
  }
}

// The damage test of a force term (theory.md §6, erratum E3): a bond whose
// extension |y| - |xi| exceeds its critical extension s0 |xi| breaks for good.
struct ExtensionBeyondCritical {
  template <class Bond, class Kin>
  bool operator()(const Bond& b, const Kin& kin) const {
    return kin.ext > b.template ch<Channel::CriticalExtension>();
  }
};

// Per-bond kinematics for terms that need the deformed bond, from the
// displacements of both ends.
template <class Bond>
inline BondKinematics kinematics(const FieldView& f, const Bond& b) {
  return bond_kinematics(b.g.xx, b.g.xy, b.g.len, f.ux[b.j] - f.ux[b.k], f.uy[b.j] - f.uy[b.k]);
}

// The linearised extension n . eta of a bond.
template <class Bond>
inline double linear_extension(const FieldView& f, const Bond& b) {
  return b.g.nx * (f.ux[b.j] - f.ux[b.k]) + b.g.ny * (f.uy[b.j] - f.uy[b.k]);
}

// The force density f_k, the sums of a force term.
inline void write_force(const FieldView& f, std::ptrdiff_t cell, const std::array<double, 2>& s) {
  f.fx[cell] = s[0];
  f.fy[cell] = s[1];
}

}  // namespace pdsim::kernels
