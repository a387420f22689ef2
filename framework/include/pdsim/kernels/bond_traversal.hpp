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
//   std::array<double, kSums> operator()(const Bond&, int i, State) const;
//   void finish(std::ptrdiff_t cell, const std::array<double, kSums>&) const;
// and, where it needs them,
//   State state(const Bond&, int i) const;  per-bond kinematics (else NoState)
//   using Breaks = <damage test>;           a force term's damage test (void: none)
//   void at_offset(const BondGeometry&);    per-offset constants (per bond on the list)
//   static constexpr bool kEndWeights;      true when it reads bond.own()
//   static constexpr unsigned kReads;       the channels it reads (channel_bit; default all)
//   static constexpr bool kFlagsBreaks;     the form of its damage loop (kTermFlagsBreaks)
// with Bond a StencilBonds (the bonds of one offset of a segment) or a
// ListBond, and i the bond's index in it: one interface, geometry g, end
// points k(i) and j(i), eta = u_j - u_k as ex(i), ey(i), channels ch<C>(i)
// and own(i, v).  State and sums pass by value.
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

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

// The bonds of one offset of a stencil segment: bond i joins point
// k = cell0 + i to j = k + lin.  Terms read a bond as (view, i): a view is
// made once per offset, outside the vectorised loop, and only the scalar i
// enters the loop (an aggregate made per bond inside an `omp simd` loop and
// passed on by reference is kept in memory, and the loop is not vectorised).
template <bool Deep>
struct StencilBonds {
  static constexpr bool kDeep = Deep;  // every neighbour has the point's own weights
  BondGeometry g;
  OffsetCoefs<Deep> c;
  const double* share;  // per-end weights of end k (null: 1)
  std::ptrdiff_t k0, j0;
  const double* __restrict uxk;
  const double* __restrict uyk;
  const double* __restrict uxj;
  const double* __restrict uyj;
  [[gnu::always_inline]] std::ptrdiff_t k(int i) const { return k0 + i; }
  [[gnu::always_inline]] std::ptrdiff_t j(int i) const { return j0 + i; }
  // eta = u_j - u_k.
  [[gnu::always_inline]] double ex(int i) const { return uxj[i] - uxk[i]; }
  [[gnu::always_inline]] double ey(int i) const { return uyj[i] - uyk[i]; }
  template <Channel C>
  [[gnu::always_inline]] double ch(int i) const {
    return c[C][i];
  }
  // The part of a symmetric bond value v that belongs to end k: with the
  // moment correction's per-end weights v 2 g_k / (g_k + g_j) (theory.md
  // §5.2), else v.  Read only by terms with kEndWeights.
  [[gnu::always_inline]] double own(int i, double v) const { return share ? v * share[i] : v; }
};

// Listed bond q from point k to point j (the index i is not used).
struct ListBond {
  static constexpr bool kDeep = false;
  BondGeometry g;
  const BondSystem& b;
  std::size_t q;
  std::ptrdiff_t kk, jj;
  double eta_x, eta_y;
  std::ptrdiff_t k(int) const { return kk; }
  std::ptrdiff_t j(int) const { return jj; }
  double ex(int) const { return eta_x; }
  double ey(int) const { return eta_y; }
  template <Channel C>
  double ch(int) const {
    return b.list.ch[static_cast<int>(C)][q];
  }
  double own(int, double v) const { return b.weights.empty() ? v : v * own_energy_share(b, kk, jj, g.o); }
};

// No per-bond state (terms that need only the reference bond).
struct NoState {};

template <class Term>
inline constexpr bool kTermBreaks = [] {
  if constexpr (requires { typename Term::Breaks; })
    return !std::is_void_v<typename Term::Breaks>;
  else
    return false;
}();

// How a force term's fused damage loop tells that a bond broke
// (Term::kFlagsBreaks): true, a 0/1 flag per bond, as wide as a double,
// stored in the loop and scanned after it; false (default), an any-broke
// reduction and a second walk of the offset when it is set.  GCC runs the
// bond-based force scalar in the second form (3.5 times slower), and the
// state-based force in s43 is 2.5-5 % faster in it; docs/performance.md.
template <class Term>
inline constexpr bool kTermFlagsBreaks = [] {
  if constexpr (requires { Term::kFlagsBreaks; })
    return Term::kFlagsBreaks;
  else
    return false;
}();

// Whether a force term's damage test compares a measure of the bond with
// its critical extension (Breaks::measure(kin)): then no bond whose measure
// stays below the smallest critical extension of its offset can break
// (BondCoefficients::critical_floor).
template <class Term>
inline constexpr bool kTermBreaksAboveFloor = [] {
  if constexpr (kTermBreaks<Term>) return requires(BondKinematics kin) {
      Term::Breaks::measure(kin);
    };
  else
    return false;
}();

// The force evaluations a segment takes the exact damage loop for once its
// floor loop met a bond beyond the floor: near a crack tip the floor loop
// would walk most offsets twice.
inline constexpr std::uint8_t kNearCriticalEvaluations = 16;

template <class Term>
inline constexpr bool kTermEndWeights = [] {
  if constexpr (requires { Term::kEndWeights; })
    return Term::kEndWeights;
  else
    return false;
}();

// The channels a term reads (static constexpr unsigned kReads, a bit per
// Channel); all, where it does not say.
template <class Term>
inline constexpr unsigned kTermReads = [] {
  if constexpr (requires { Term::kReads; })
    return Term::kReads;
  else
    return kAllChannels;
}();

template <class Term, class Bond>
concept HasState = requires(const Term& t, const Bond& b) {
  t.state(b, 0);
};

template <class Term, class Bond>
[[gnu::always_inline]] inline auto term_state(const Term& term, const Bond& b, int i) {
  if constexpr (HasState<Term, Bond>)
    return term.state(b, i);
  else
    return NoState{};
}

// A term's constants that depend only on the reference bond (products of
// its geometry and the term's own constants) are made once per stencil
// offset by its at_offset(bonds), given the offset's bonds (StencilBonds or
// a ListBond), where it has one: written into the bond loop they sit under
// the live mask, and GCC then computes them per bond.  In a deep segment
// the channels are the offset's too (b.ch<C>(0)).
template <class Term, class Bond>
[[gnu::always_inline]] inline void prepare_offset(Term& term, const Bond& b) {
  if constexpr (requires { term.at_offset(b); }) term.at_offset(b);
}

// acc[q][i] += r[q] for a live bond, unrolled over q: a loop over the sums
// inside the bond loop would keep r in memory and stop the vectoriser.
template <std::size_t N, std::size_t... Q>
[[gnu::always_inline]] inline void accumulate_each(double (&acc)[N][kMaxSegmentLength], int i, bool live,
                                                   std::array<double, N> r, std::index_sequence<Q...>) {
  ((acc[Q][i] += live ? std::get<Q>(r) : 0.0), ...);
}
template <std::size_t N>
[[gnu::always_inline]] inline void accumulate(double (&acc)[N][kMaxSegmentLength], int i, bool live,
                                              std::array<double, N> r) {
  accumulate_each(acc, i, live, r, std::make_index_sequence<N>{});
}

// One stencil segment: per offset one unit-stride loop over the segment's
// points, which the compiler vectorises.  A force term's damage test costs
// one compare and an OR: breaking is rare, and only then a second loop finds
// which bonds broke (the same arithmetic, so the same bonds:
// -ffp-contract=off).
template <bool Deep, bool Bits, class Term>
void stencil_segment(const KernelArgs& a, const Segment& s, const Term& shared_term) {
  const Term segment_term = shared_term;
  constexpr std::size_t N = Term::kSums;
  alignas(64) double acc[N][kMaxSegmentLength] = {};
  alignas(64) double share[kMaxSegmentLength];
  // A force term's break flags, as wide as a double: a flag byte per bond
  // makes the loop run 64 bonds per iteration, and spill.
  alignas(64)
      std::int64_t broke[kTermFlagsBreaks<Term> || (!Deep && kTermBreaksAboveFloor<Term>) ? kMaxSegmentLength : 1];
  const bool own = kTermEndWeights<Term> && !Deep && !a.bonds.weights.empty();
  const bool damage = kTermBreaks<Term> && Bits && a.damage;
  const Stencil& st = a.bonds.stencil;
  // A shallow segment reads its critical extensions only at the offsets
  // where a bond's measure exceeds the offset's floor
  // (BondCoefficients::critical_floor), unless a bond came near its
  // critical extension in the last evaluations (BondSystem::near_critical):
  // floor is null then, and every offset reads them.
  const double* floor = nullptr;
  std::uint8_t* near = nullptr;
  if constexpr (!Deep && kTermBreaksAboveFloor<Term> && !kTermEndWeights<Term>) {
    if (damage && a.near_critical) {
      const std::size_t index = static_cast<std::size_t>(&s - a.bonds.segments.data());  // s is an element of segments
      near = a.near_critical + index;
      if (*near == 0)
        floor = a.bonds.coef.critical_floor.data() + index * static_cast<std::size_t>(st.size());
      else
        --*near;
    }
  }
  // After bonds of offset o broke (flags in `over`), the sums of a point i
  // of them made again over offsets 0..o, bond by bond: the floor loop added
  // those bonds.  Point i is read as a segment of one point (index 0), its
  // coefficients from the per-bond arrays or from the pool entry of its
  // piece.  The operations and their order are the vector loop's, so the
  // sums are bitwise those of the exact loop.
  const auto sum_again = [&](int i, int o, const unsigned char* over) {
    for (std::size_t q = 0; q < N; ++q) acc[q][i] = 0.0;
    const BondCoefficients& coef = a.bonds.coef;
    const BondPiece* piece = s.pieced ? coef.pieces.data() + s.coef : nullptr;  // offset 0's first piece
    const SegmentCoefs<false, kTermReads<Term>> arrays(a.bonds, s);
    for (int p = 0; p <= o; ++p) {
      OffsetCoefs<false> c;
      if (s.pieced) {
        while (piece->end <= i) ++piece;
        const double* v = coef.pool.data() + static_cast<std::size_t>(piece->entry) * kChannelCount;
        for (int q = 0; q < kChannelCount; ++q)
          c.ch[q].p = a.bonds.channels.has(static_cast<Channel>(q)) ? v + q : nullptr;
        while (piece->end < s.length) ++piece;
        ++piece;  // the next offset's first piece
      } else {
        c = arrays.at(p);
        for (auto& ch : c.ch) ch.p = ch.p ? ch.p + i : nullptr;
      }
      const std::ptrdiff_t lin = st.lin[p], k = s.cell0 + i;
      const double* uxk = a.fields.ux + k;
      const double* uyk = a.fields.uy + k;
      const StencilBonds<false> b{stencil_geometry(st, p), c, nullptr, k, k + lin, uxk, uyk, uxk + lin, uyk + lin};
      Term term = segment_term;
      prepare_offset(term, b);
      const bool on = (segment_bits(a.alive, s, p)[i / 64] >> (i % 64)) & 1u;
      accumulate(acc, i, on && !(p == o && over[i]), term(b, 0, term_state(term, b, 0)));
    }
  };
  // The pass of one offset, inlined into the segment loop: a shallow
  // segment by an edge has a few points, and a call per offset cost the
  // bond-based force with damage 8 % (docs/performance.md).
  const auto offset_pass = [&](int o, std::ptrdiff_t lin, const OffsetCoefs<Deep>& c, auto tag, const unsigned char* on,
                               unsigned char* over) __attribute__((always_inline))
                               ->bool {
    Term term = segment_term;  // this offset's own: its pointers are loop-invariant
    // Its own __restrict pointers: with the bonds made by a helper function
    // the bond-based force without damage ran 40 % slower.
    const double* __restrict uxk = a.fields.ux + s.cell0;
    const double* __restrict uyk = a.fields.uy + s.cell0;
    const StencilBonds<Deep> b{stencil_geometry(st, o),
                               c,
                               own ? own_energy_share(a.bonds, s, o, lin, share) : nullptr,
                               s.cell0,
                               s.cell0 + lin,
                               uxk,
                               uyk,
                               uxk + lin,
                               uyk + lin};
    prepare_offset(term, b);
    // The plain loop and the damage loops that store a flag per bond run
    // over the segment's lanes (Segment::lanes): whole vectors, no scalar
    // remainder.  What they give the points past the end (sums, flags) is
    // never read: the scans stop at the length.  The any-broke loops stop
    // there too (an extra lane would set the flag).  A shallow segment
    // without bond state keeps its length: its loop is masked by the
    // stiffness anyway, GCC ends it with one masked vector, and over the
    // lanes the bond-based force ran 4 % slower.
    const int last = s.length, end = Bits || Deep ? s.lanes : s.length;
    // The stiffness is read only where it tells whether a bond exists
    // (bond_on): a pass that reads no stiffness may hold none (a pieced
    // segment expands only the channels a pass reads).
    const auto alive = [&](int i) __attribute__((always_inline)) {
      if constexpr (Bits || Deep)
        return bond_on<Deep, Bits>(tag, on, 0.0, i);
      else
        return bond_on<Deep, Bits>(tag, on, b.c[Channel::Stiffness][i], i);
    };
    if constexpr (kTermBreaks<Term>) {
      if (damage) {
        using Breaks = typename Term::Breaks;
        if constexpr (!Deep && kTermBreaksAboveFloor<Term>) {
          if (floor) {
            // Every bond added as alive, with a flag where its measure
            // exceeds the floor: only then are the critical extensions read
            // (the bonds walked again), and the bonds that broke taken out of
            // the sums.  Flags as wide as a double (see broke): under an
            // any-beyond reduction GCC runs this loop scalar.
            const double fl = floor[o];
#pragma omp simd
            for (int i = 0; i < end; ++i) {
              const bool al = alive(i);
              broke[i] = static_cast<std::int64_t>(al & (Breaks::measure(term_state(term, b, i)) > fl));
              accumulate(acc, i, al, term(b, i, term_state(term, b, i)));
            }
            std::int64_t beyond = 0;
            for (int i = 0; i < last; ++i) beyond |= broke[i];
            if (beyond == 0) return false;
            *near = kNearCriticalEvaluations;
            floor = nullptr;  // the segment's other offsets take the exact loop
#pragma omp simd
            for (int i = 0; i < last; ++i) {
              broke[i] &= static_cast<std::int64_t>(Breaks{}(b, i, term_state(term, b, i)));
            }
            std::int64_t any = 0;
            for (int i = 0; i < last; ++i) any |= broke[i];
            if (any == 0) return false;
            for (int i = 0; i < last; ++i) over[i] = static_cast<unsigned char>(broke[i]);
            for (int i = 0; i < last; ++i) {
              if (over[i]) sum_again(i, o, over);
            }
            return true;
          }
        }
        if constexpr (kTermFlagsBreaks<Term>) {
          // Each bond's break flag stored as the loop runs, then one scan.
#pragma omp simd
          for (int i = 0; i < end; ++i) {
            // The state is made twice and merged by the compiler: a named
            // aggregate here is kept in memory (see StencilBonds), 3.5 times slower.
            const bool al = alive(i), brk = Breaks{}(b, i, term_state(term, b, i));
            broke[i] = static_cast<std::int64_t>(al & brk);
            accumulate(acc, i, al & !brk, term(b, i, term_state(term, b, i)));
          }
          std::int64_t any = 0;
          for (int i = 0; i < last; ++i) any |= broke[i];
          if (any == 0) return false;
          for (int i = 0; i < last; ++i) over[i] = static_cast<unsigned char>(broke[i]);
          return true;
        } else {
          // An any-broke flag, and the rare offsets where a bond broke
          // walked again to record which.
          long long any = 0;  // as wide as a double: an int would pair two vectors of doubles per iteration
          const auto bond = [&](int i) __attribute__((always_inline)) {
            const bool al = alive(i), brk = Breaks{}(b, i, term_state(term, b, i));
            any |= static_cast<long long>(al & brk);
            accumulate(acc, i, al & !brk, term(b, i, term_state(term, b, i)));
          };
          if constexpr (Deep) {
            // GCC's own vectoriser, told the bonds are independent, keeps
            // the flag in a register; under `omp simd reduction` it kept it
            // on the stack (a store and a load per 8 bonds), and the
            // state-based force with damage of a single crystal ran 6 %
            // slower.  In shallow segments the reduction is the faster form
            // (docs/performance.md).
#pragma GCC ivdep
            for (int i = 0; i < last; ++i) bond(i);
          } else {
#pragma omp simd reduction(| : any)
            for (int i = 0; i < last; ++i) bond(i);
          }
          if (!any) return false;
          for (int i = 0; i < last; ++i) over[i] = alive(i) && Breaks{}(b, i, term_state(term, b, i));
          return true;
        }
      }
    }
    (void)over;
#pragma omp simd
    for (int i = 0; i < end; ++i) accumulate(acc, i, alive(i), term(b, i, term_state(term, b, i)));
    return false;
  };
  segment_loop<Deep, Bits, kTermReads<Term>>(a.bonds, s, a.alive, offset_pass);
  for (int i = 0; i < s.length; ++i) {
    std::array<double, N> sums;
    for (std::size_t q = 0; q < N; ++q) sums[q] = acc[q][i];
    segment_term.finish(s.cell0 + i, sums);
  }
}

// The listed points [block.begin, block.end), one bond at a time.
template <class Term>
void list_points(const KernelArgs& a, Block block, const Term& shared_term) {
  Term term = shared_term;
  constexpr std::size_t N = Term::kSums;
  const NeighbourList& l = a.bonds.list;
  for (std::size_t p = block.begin; p < block.end; ++p) {
    std::array<double, N> acc{};
    list_loop(l, p, [&](std::ptrdiff_t k, std::ptrdiff_t j, std::size_t q, bool on) {
      const ListBond b{
          list_geometry(l, q), a.bonds, q, k, j, a.fields.ux[j] - a.fields.ux[k], a.fields.uy[j] - a.fields.uy[k]};
      prepare_offset(term, b);
      const auto kin = term_state(term, b, 0);
      if constexpr (kTermBreaks<Term>) {
        if (a.damage && on && typename Term::Breaks{}(b, 0, kin)) {
          a.list_alive[q] = 0;
          on = false;
        }
      }
      const std::array<double, N> r = term(b, 0, kin);
      for (std::size_t c = 0; c < N; ++c) acc[c] += on ? r[c] : 0.0;
    });
    term.finish(l.point[p], acc);
  }
}

// A force term run without its damage test (KernelArgs::damage false): the
// same term with no test, so that its segment loops hold only the plain bond
// loop, which reads no critical extension (a pieced segment expands one
// channel less).  With the damage loops beside it in one function GCC
// inlined less: the pieced s43 force ran 5-7 % slower, or, with the loops
// forced inline, the bond-based force with bond state and no test 3 %.
template <class Term>
struct WithoutDamageTest : Term {
  using Breaks = void;
  static constexpr unsigned kReads = kTermReads<Term> & ~channel_bit(Channel::CriticalExtension);
};

// Runs a term over the bonds of a block, by the path the bond system uses.
template <class Term>
void for_bonds(const KernelArgs& a, Block block, const Term& term) {
  if constexpr (kTermBreaks<Term>) {
    if (!a.damage) return for_bonds(a, block, WithoutDamageTest<Term>{term});
  }
  const BondSystem& b = a.bonds;
  if (b.use_neighbour_list) return list_points(a, block, term);
  for (std::size_t s = block.begin; s < block.end; ++s) {
    dispatch_segment(b, b.segments[s],
                     [&]<bool Deep, bool Bits>(const Segment& seg) { stencil_segment<Deep, Bits>(a, seg, term); });
  }
}

// The damage test of a force term (theory.md §6, erratum E3): a bond whose
// extension |y| - |xi| exceeds its critical extension s0 |xi| breaks for good.
struct ExtensionBeyondCritical {
  template <class Bond>
  [[gnu::always_inline]] bool operator()(const Bond& b, int i, BondKinematics kin) const {
    return measure(kin) > b.template ch<Channel::CriticalExtension>(i);
  }
  // What is compared with the critical extension.
  [[gnu::always_inline]] static double measure(BondKinematics kin) { return kin.ext; }
};

// Per-bond kinematics for terms that need the deformed bond.
template <class Bond>
[[gnu::always_inline]] inline BondKinematics kinematics(const Bond& b, int i) {
  return bond_kinematics(b.g.xx, b.g.xy, b.g.len, b.ex(i), b.ey(i));
}

// The linearised extension n . eta of a bond.
template <class Bond>
[[gnu::always_inline]] inline double linear_extension(const Bond& b, int i) {
  return b.g.nx * b.ex(i) + b.g.ny * b.ey(i);
}

// The force density f_k, the sums of a force term.
inline void write_force(const FieldView& f, std::ptrdiff_t cell, const std::array<double, 2>& s) {
  f.fx[cell] = s[0];
  f.fy[cell] = s[1];
}

}  // namespace pdsim::kernels
