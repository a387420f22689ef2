#pragma once
// The two bond traversals every kernel shares.  Both visit the bonds of a
// point in stencil order, so the sums, and therefore the results, are the
// same for any thread count (each point sums its own bonds; no atomics).
//
// Stencil path: offsets outside, points inside, structure-of-arrays fields:
// the inner loop, written by each kernel in `body`, is a unit-stride stencil
// the compiler vectorises.  body(o, lin, coefs, word, first, last) handles
// points [first, last) of the segment for offset o and returns the bits of
// bonds it broke (0 outside the damage pass).
//
// Neighbour-list path: explicit bond lists, for irregular point sets and as
// a check of the stencil path.
#include <cstdint>

#include "pdsim/kernels/segment_access.hpp"

namespace pdsim::kernels {

template <bool Deep, bool Bits, class Body>
inline void segment_loop(const BondSystem& b, const Segment& s, std::uint64_t* alive, Body&& body) {
  const Stencil& st = b.stencil;
  const int n = st.size();
  for (int o = 0; o < n; ++o) {
    const OffsetCoefs<Deep> c = offset_coefs<Deep>(b, s, o);
    std::uint64_t* bits = Bits ? segment_bits(alive, s, o) : nullptr;
    for_each_word(s, [&](int w, int first, int last) {
      const std::uint64_t word = Bits ? bits[w] : ~std::uint64_t{0};
      const std::uint64_t broken = body(o, st.lin[o], c, word, first, last);
      if (Bits && broken) bits[w] = word & ~broken;
    });
  }
}

// Calls fn.template operator()<Deep, Bits>(segment) with the instantiation
// that fits the segment.
template <class Fn>
inline void dispatch_segment(const BondSystem& b, const Segment& s, Fn&& fn) {
  if (s.deep) {
    if (b.has_bond_state) fn.template operator()<true, true>(s);
    else fn.template operator()<true, false>(s);
  } else {
    if (b.has_bond_state) fn.template operator()<false, true>(s);
    else fn.template operator()<false, false>(s);
  }
}

inline bool bit_set(std::uint64_t word, int i) { return (word >> (i & 63)) & 1u; }

// Neighbour-list path: body(k, j, bond index, alive) per bond of point p.
template <class Body>
inline void list_loop(const NeighbourList& l, std::size_t p, Body&& body) {
  const std::ptrdiff_t k = l.point[p];
  for (std::size_t q = l.begin[p]; q < l.begin[p + 1]; ++q) {
    const bool alive = l.alive[q] != 0;
    body(k, l.neighbour[q], q, alive);
  }
}

}  // namespace pdsim::kernels
