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

template <bool Deep>
inline OffsetCoefs<Deep> offset_coefs(const BondSystem& b, const Segment& s, int o) {
  OffsetCoefs<Deep> c;
  for (int q = 0; q < kChannelCount; ++q) {
    if constexpr (Deep) {
      const std::vector<double>& t = b.coef.table[q];
      c.ch[q].v = t.empty() ? 0.0 : t[static_cast<std::size_t>(s.table) * b.stencil.size() + o];
    } else {
      const std::vector<double>& v = b.coef.shallow[q];
      c.ch[q].p = v.empty() ? nullptr : v.data() + s.coef + static_cast<std::size_t>(o) * s.length;
    }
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

}  // namespace pdsim::kernels
