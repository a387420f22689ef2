#pragma once
// Coefficient access for the stencil kernels.  A deep segment reads one
// value per offset from its table (broadcast); a shallow one reads a
// contiguous array per offset.  Templating on Deep lets the compiler drop
// the loads of the deep case entirely.
#include <cstdint>

#include "pdsim/lattice/bond_system.hpp"

namespace pdsim::kernels {

template <bool Deep>
struct Coef {
  const double* p = nullptr;
  double v = 0.0;
  [[gnu::always_inline]] double operator[](int i) const {
    if constexpr (Deep) {
      (void)i;
      return v;
    } else {
      return p[i];
    }
  }
};

// The channels of one offset of a segment (bond_system.hpp); a channel the
// bond system does not hold reads 0 (deep) or is never read (shallow).
template <bool Deep>
struct OffsetCoefs {
  Coef<Deep> ch[kChannelCount];
  [[gnu::always_inline]] const Coef<Deep>& operator[](Channel c) const { return ch[static_cast<int>(c)]; }
};

// The coefficient rows of a segment, found once for all its offsets: the
// channels in Reads that the bond system holds (a bit per Channel).  A deep
// segment reads offset o's value from its table row, a shallow one the
// array of offset o; unread channels stay empty.  Made per offset (the
// checks of every channel and the table index) this cost the linear force
// of a single crystal 10 % once the loops ran over whole vectors.
template <bool Deep, unsigned Reads>
struct SegmentCoefs {
  const double* row[kChannelCount] = {};
  std::ptrdiff_t length;  // shallow: between two offsets' arrays
  SegmentCoefs(const BondSystem& b, const Segment& s) : length(s.length) {
    for (int q = 0; q < kChannelCount; ++q) {
      const std::vector<double>& v = Deep ? b.coef.table[q] : b.coef.shallow[q];
      if (((Reads >> q) & 1u) && !v.empty())
        row[q] = v.data() + (Deep ? static_cast<std::size_t>(s.table) * b.stencil.size() : s.coef);
    }
  }
  [[gnu::always_inline]] OffsetCoefs<Deep> at(int o) const {
    OffsetCoefs<Deep> c;
    for (int q = 0; q < kChannelCount; ++q) {
      if (!((Reads >> q) & 1u) || !row[q]) continue;
      if constexpr (Deep)
        c.ch[q].v = row[q][o];
      else
        c.ch[q].p = row[q] + o * length;
    }
    return c;
  }
};

// The coefficients of one offset of a pieced segment, expanded from its
// pieces (starting at p) into `out`, one row per channel, for the channels
// in Reads that the bond system holds; returns the next offset's first
// piece.  The pool entry of a piece is read once, and the bond loop then
// reads `out` with unit stride from L1, as it reads the per-bond arrays of
// other shallow segments from memory.  Pieces are short (a grain spans a few
// dozen points), so each is written in whole vectors from its start, two of
// them without a test (a loop whose trip count changes from piece to piece
// costs a mispredicted branch per piece): the values written past its end
// are overwritten by the next piece, or lie in the padding.  The last piece
// is written through the segment's lanes (Segment::lanes).
inline constexpr int kExpandWidth = 8;
using ExpandedCoefs = double[kChannelCount][kMaxSegmentLength + 2 * kExpandWidth];
inline constexpr unsigned kAllChannels = (1u << kChannelCount) - 1;

template <unsigned Reads>
inline const BondPiece* expand_pieces(const BondSystem& b, const BondPiece* p, const Segment& s, ExpandedCoefs& out,
                                      OffsetCoefs<false>& c) {
  bool held[kChannelCount];
  for (int q = 0; q < kChannelCount; ++q) {
    held[q] = ((Reads >> q) & 1u) && b.channels.has(static_cast<Channel>(q));
    c.ch[q].p = held[q] ? out[q] : nullptr;
  }
  const double* pool = b.coef.pool.data();
  const auto fill = [&](int q, double value, int i, int end) __attribute__((always_inline)) {
    double* __restrict to = out[q] + i;
    for (int t = 0; t < 2 * kExpandWidth; ++t) to[t] = value;
    for (int x = 2 * kExpandWidth; x < end - i; x += kExpandWidth) {
      for (int t = 0; t < kExpandWidth; ++t) to[x + t] = value;
    }
  };
  for (int i = 0; i < s.length; ++p) {
    const double* v = pool + static_cast<std::size_t>(p->entry) * kChannelCount;
    const int end = p->end == s.length ? s.lanes : p->end;
    if constexpr (Reads & channel_bit(Channel::Stiffness)) {
      if (held[0]) fill(0, v[0], i, end);
    }
    if constexpr (Reads & channel_bit(Channel::Dilatation)) {
      if (held[1]) fill(1, v[1], i, end);
    }
    if constexpr (Reads & channel_bit(Channel::CriticalExtension)) {
      if (held[2]) fill(2, v[2], i, end);
    }
    i = end;
  }
  return p;
}

// Alive bits of offset o of a segment: one 64-bit word per 64 points.
inline std::uint64_t* segment_bits(std::uint64_t* alive, const Segment& s, int o) {
  return alive + s.bits + static_cast<std::size_t>(o) * s.words;
}
inline const std::uint64_t* segment_bits(const std::uint64_t* alive, const Segment& s, int o) {
  return alive + s.bits + static_cast<std::size_t>(o) * s.words;
}

}  // namespace pdsim::kernels
