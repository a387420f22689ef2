#pragma once
// The loops under the two bond traversals (bond_traversal.hpp).  Both visit the bonds of a
// point in stencil order, so the sums, and therefore the results, are the
// same for any thread count (each point sums its own bonds; no atomics).
//
// Stencil path: offsets outside, points inside, structure-of-arrays fields:
// the inner loop, written once in bond_traversal.hpp, is a unit-stride stencil
// the compiler vectorises.  body(o, lin, coefs, on, over) handles the
// points of the segment for offset o.  Its tag says whether some bonds are dead: then
// `on` holds the alive flags (1 or 0, one byte per bond, unpacked from the
// bits).  A damage pass returns true when bonds broke, after writing a 0/1
// flag per bond into `over`; those bonds are then cleared in the bits.
// Other passes return false.
//
// Neighbour-list path: explicit bond lists, for irregular point sets and as
// a check of the stencil path.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "pdsim/kernels/bond_math.hpp"
#include "pdsim/kernels/segment_access.hpp"

namespace pdsim::kernels {

// One byte per bit: entry b holds bit i of b in byte i.
inline constexpr std::array<std::uint64_t, 256> kByteExpand = [] {
  std::array<std::uint64_t, 256> t{};
  for (unsigned b = 0; b < 256; ++b) {
    for (unsigned i = 0; i < 8; ++i) t[b] |= static_cast<std::uint64_t>((b >> i) & 1u) << (8 * i);
  }
  return t;
}();
// Alive flags of a wholly alive segment.
alignas(64) inline constexpr std::array<unsigned char, kMaxSegmentLength> kAllAlive = [] {
  std::array<unsigned char, kMaxSegmentLength> a{};
  a.fill(1);
  return a;
}();

// The 64 alive flags of a word as bytes.
inline void unpack_bits(std::uint64_t word, unsigned char* out) {
  for (int b = 0; b < 8; ++b) {
    const std::uint64_t bytes = kByteExpand[(word >> (8 * b)) & 0xffu];
    std::memcpy(out + 8 * b, &bytes, 8);
  }
}

// Bytes of 0 or 1 back to bits: (x * 0x0102040810204080) >> 56 gathers the
// low bit of each of the eight bytes of x into one byte.
inline std::uint64_t pack_bytes(const unsigned char* in) {
  std::uint64_t bits = 0;
  for (int b = 0; b < 8; ++b) {
    std::uint64_t x;
    std::memcpy(&x, in + 8 * b, 8);
    bits |= ((x * 0x0102040810204080ull) >> 56) << (8 * b);
  }
  return bits;
}

// Tags telling a body whether it must read per-bond alive flags.
using Unmasked = std::false_type;
using Masked = std::true_type;

// One offset of a segment: the body over the whole segment, unmasked when
// every bond of this offset is alive (the common case), else with the
// unpacked flags; then the bonds it reports broken cleared in the bits.
template <bool Deep, bool Bits, class Body>
[[gnu::always_inline]] inline void offset_step(const BondSystem& b, const Segment& s, std::uint64_t* alive, int o,
                                               const OffsetCoefs<Deep>& c, Body& body, unsigned char* unpacked,
                                               unsigned char* over) {
  const std::ptrdiff_t lin = b.stencil.lin[o];
  if constexpr (!Bits) {
    body(o, lin, c, Unmasked{}, static_cast<const unsigned char*>(nullptr), static_cast<unsigned char*>(nullptr));
  } else {
    const int last_count = s.length - 64 * (s.words - 1);
    const std::uint64_t last_full = last_count == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << last_count) - 1;
    std::uint64_t* bits = segment_bits(alive, s, o);
    bool all = true;
    for (int w = 0; w < s.words; ++w) all = all && bits[w] == (w + 1 == s.words ? last_full : ~std::uint64_t{0});
    bool broke;
    if (all) {
      broke = body(o, lin, c, Unmasked{}, static_cast<const unsigned char*>(nullptr), over);
    } else {
      for (int w = 0; w < s.words; ++w) unpack_bits(bits[w], unpacked + 64 * w);
      broke = body(o, lin, c, Masked{}, static_cast<const unsigned char*>(unpacked), over);
    }
    if (broke) {  // the body wrote a 0/1 flag per bond into over[0, length)
      std::memset(over + s.length, 0, static_cast<std::size_t>(64 * s.words - s.length));
      for (int w = 0; w < s.words; ++w) bits[w] &= ~pack_bytes(over + 64 * w);
    }
  }
}

// The offsets of a pieced segment, each expanded from its pieces first;
// Reads: the channels the body reads (a bit per Channel), the ones expanded.
template <bool Bits, unsigned Reads, class Body>
void pieced_segment_loop(const BondSystem& b, const Segment& s, std::uint64_t* alive, Body& body) {
  alignas(64) unsigned char unpacked[kMaxSegmentLength];
  alignas(64) unsigned char over[kMaxSegmentLength];
  alignas(64) ExpandedCoefs expanded;
  const BondPiece* piece = b.coef.pieces.data() + s.coef;
  for (int o = 0; o < b.stencil.size(); ++o) {
    OffsetCoefs<false> c;
    // Without bond state the stiffness tells which bonds exist (bond_on).
    piece = expand_pieces < Bits ? Reads : Reads | channel_bit(Channel::Stiffness) > (b, piece, s, expanded, c);
    offset_step<false, Bits>(b, s, alive, o, c, body, unpacked, over);
  }
}

template <bool Deep, bool Bits, unsigned Reads, class Body>
inline void segment_loop(const BondSystem& b, const Segment& s, std::uint64_t* alive, Body&& body) {
  if constexpr (!Deep) {
    if (s.pieced) return pieced_segment_loop<Bits, Reads>(b, s, alive, body);
  }
  alignas(64) unsigned char unpacked[kMaxSegmentLength];
  alignas(64) unsigned char over[kMaxSegmentLength];
  // Without bond state a shallow bond exists where its stiffness is non-zero (bond_on).
  const SegmentCoefs<Deep, Bits || Deep ? Reads : Reads | channel_bit(Channel::Stiffness)> coefs(b, s);
  for (int o = 0; o < b.stencil.size(); ++o) {
    const OffsetCoefs<Deep> c = coefs.at(o);
    offset_step<Deep, Bits>(b, s, alive, o, c, body, unpacked, over);
  }
}

// Calls fn.template operator()<Deep, Bits>(segment) with the instantiation
// that fits the segment.
template <class Fn>
inline void dispatch_segment(const BondSystem& b, const Segment& s, Fn&& fn) {
  if (s.deep) {
    if (b.has_bond_state)
      fn.template operator()<true, true>(s);
    else
      fn.template operator()<true, false>(s);
  } else {
    if (b.has_bond_state)
      fn.template operator()<false, true>(s);
    else
      fn.template operator()<false, false>(s);
  }
}

// Whether bond i of the current call exists and is alive: from the unpacked
// flags when masked; every bond when unmasked with bond state (all alive);
// without bond state every bond of a deep segment exists and a shallow bond
// exists when its stiffness is non-zero.
template <bool Deep, bool Bits, class Tag>
inline bool bond_on(Tag, const unsigned char* on, double cb, int i) {
  (void)on;
  (void)cb;
  (void)i;
  if constexpr (Bits && Tag::value) {
    return on[i] != 0;
  } else if constexpr (Bits || Deep) {
    return true;
  } else {
    return cb != 0.0;
  }
}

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
