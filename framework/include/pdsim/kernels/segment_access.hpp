#pragma once
// Coefficient access for the stencil kernels.  A deep segment reads one
// value per offset from its table (broadcast); a shallow one reads a
// contiguous array per offset.  Templating on Deep lets the compiler drop
// the loads of the deep case entirely.
#include <algorithm>
#include <cstdint>

#include "pdsim/lattice/bond_system.hpp"

namespace pdsim::kernels {

template <bool Deep>
struct Coef {
  const double* p = nullptr;
  double v = 0.0;
  double operator[](int i) const {
    if constexpr (Deep) {
      (void)i;
      return v;
    } else {
      return p[i];
    }
  }
};

template <bool Deep>
struct OffsetCoefs {
  Coef<Deep> gd, cb, ecrit;
};

template <bool Deep>
inline OffsetCoefs<Deep> offset_coefs(const BondSystem& b, const Segment& s, int o) {
  OffsetCoefs<Deep> c;
  if constexpr (Deep) {
    const std::size_t t = static_cast<std::size_t>(s.table) * b.stencil.size() + o;
    c.gd.v = b.coef.table_gd.empty() ? 0.0 : b.coef.table_gd[t];
    c.cb.v = b.coef.table_cb[t];
    c.ecrit.v = b.coef.table_ecrit.empty() ? 0.0 : b.coef.table_ecrit[t];
  } else {
    const std::size_t at = s.coef + static_cast<std::size_t>(o) * s.length;
    c.gd.p = b.coef.gd.empty() ? nullptr : b.coef.gd.data() + at;
    c.cb.p = b.coef.cb.data() + at;
    c.ecrit.p = b.coef.ecrit.empty() ? nullptr : b.coef.ecrit.data() + at;
  }
  return c;
}

// Alive bits of offset o of a segment: one 64-bit word per 64 points.
inline std::uint64_t* segment_bits(std::uint64_t* alive, const Segment& s, int o) {
  return alive + s.bits + static_cast<std::size_t>(o) * s.words;
}
inline const std::uint64_t* segment_bits(const std::uint64_t* alive, const Segment& s, int o) {
  return alive + s.bits + static_cast<std::size_t>(o) * s.words;
}

// Calls body(word_index, first, last) for the 64-point chunks of a segment.
template <class Body>
inline void for_each_word(const Segment& s, Body&& body) {
  for (int w = 0; w < s.words; ++w) {
    const int first = w * 64;
    body(w, first, std::min(s.length, first + 64));
  }
}

}  // namespace pdsim::kernels
