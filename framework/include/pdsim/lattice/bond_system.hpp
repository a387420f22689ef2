#pragma once
// Everything the bond kernels read: the stencil, the point segments, the bond
// coefficients and the alive bits.  Built once per run by the assembly code.
//
// Segments.  Each grid row is cut into runs of consecutive existing points.
// A "deep" run holds points whose whole family is complete, of one grain and
// uncut: all their bonds are regular, so a bond's coefficients depend on its
// offset only and come from a per-(grain, no-fail) table.  Other runs are
// "shallow": near surfaces, grain boundaries, cracks or no-fail edges.
//
// A shallow bond's coefficients are a function of its offset and of the
// bond classes of its two ends (a class: grain, no-fail flag and correction
// factors, bitwise; a missing or hidden neighbour is the void class).  Inside
// a polycrystal's grains, away from free surfaces, the classes change only
// at grain boundaries, so along a run a bond's coefficients change rarely.
// Such a run is "pieced": per offset it lists pieces, stretches of points
// whose bonds share one entry of a pool of coefficients, one table over the
// (offset, class, class) triples that occur.  The kernels expand the pieces
// of an offset into a small buffer and read it with unit stride.  Runs whose
// classes change at nearly every point (within a horizon of a free surface,
// or with per-point correction weights) carry per-bond coefficient arrays
// instead, laid out [offset][point of the run].
//
// Coefficients of a bond (k, j) live in named channels (theory.md §3, §5,
// §6), premultiplied by 1/|xi| so that the kernels multiply them by the
// extension |y| - |xi| directly:
//   stiffness           c = b'_kj w_kj / |xi|  (or c'_kj)  (bond stiffness with surface correction)
//   dilatation          g = Gd_kj w_kj / |xi|              (dilatation weight, OSB only)
//   critical_extension  s0_kj |xi|                         (+inf: never breaks; with damage only)
// A material declares the channels its kernels read (Material::channels);
// the model builder fills those and no others.  A bond that does not exist
// (neighbour void, crossed by a pre-crack) has every channel 0 and, with bond
// state, a cleared alive bit.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "pdsim/lattice/stencil.hpp"

namespace pdsim {

struct Segment {
  int row = 0;
  int i0 = 0;
  int length = 0;
  std::ptrdiff_t cell0 = 0;  // grid index of the first point
  bool deep = false;
  bool pieced = false;   // shallow with pieces (else per-bond arrays)
  int table = -1;        // deep: coefficient table
  std::size_t coef = 0;  // shallow: first entry in the per-bond arrays, or the first piece
  std::size_t bits = 0;  // first word of the alive bits (layout [offset][word])
  int words = 0;         // ceil(length / 64)
  // The points the bond loops that keep a result per bond (sums, break
  // flags) run over: the length rounded up to whole vectors of kVectorLanes
  // where every neighbour of those extra points is a grid cell, else the
  // length.  What they give the extra points is dropped; their bonds spare
  // the loop its scalar remainder (a segment of 6 points by an edge ran
  // 4-wide and twice scalar).
  int lanes = 0;
};

inline constexpr int kMaxSegmentLength = 256;
// The doubles in one vector of the widest instruction set the kernels are
// built for (AVX-512); kMaxSegmentLength is a multiple of it.
inline constexpr int kVectorLanes = 8;

// Per-point angular weights of the moment-matching surface correction
// (theory.md §5.2), structure of arrays over the cells; empty without it.
//   h_k(phi) = e0 + e1 cos 2phi + e2 sin 2phi                 (dilatation)
//   g_k(phi) = c0 + c1 cos 2phi + c2 sin 2phi + c3 cos 4phi + c4 sin 4phi
// Both have period pi, so the weight of a point at a bond and at the reversed
// bond is the same formula: the kernels evaluate them from the per-offset
// basis values of the stencil, and no bond stores them.
struct PointWeights {
  std::vector<double> h[3];
  std::vector<double> g[5];
  bool empty() const { return h[0].empty() && g[0].empty(); }
  bool has_dilatation() const { return !h[0].empty(); }
  double h_at(std::ptrdiff_t c, const Stencil& st, int o) const {
    return h[0][c] + h[1][c] * st.cos2[o] + h[2][c] * st.sin2[o];
  }
  double g_at(std::ptrdiff_t c, const Stencil& st, int o) const {
    return g[0][c] + g[1][c] * st.cos2[o] + g[2][c] * st.sin2[o] + g[3][c] * st.cos4[o] + g[4][c] * st.sin4[o];
  }
  // max over phi of |h_k(phi)|, an upper bound for Gershgorin rows.
  double h_bound(std::ptrdiff_t c) const;
  // Bitwise equality of all weights of two cells.
  bool same(std::ptrdiff_t a, std::ptrdiff_t b) const;
  std::size_t bytes() const;
};

enum class Channel : int { Stiffness = 0, Dilatation = 1, CriticalExtension = 2 };
inline constexpr int kChannelCount = 3;
inline constexpr unsigned channel_bit(Channel c) {
  return 1u << static_cast<int>(c);
}
// The channel's name in messages and docs ("stiffness", ...).
const char* channel_name(Channel c);

// A set of channels, as a bit mask.
struct ChannelSet {
  unsigned bits = 0;
  ChannelSet() = default;
  ChannelSet(std::initializer_list<Channel> list) {
    for (Channel c : list) add(c);
  }
  void add(Channel c) { bits |= 1u << static_cast<int>(c); }
  bool has(Channel c) const { return (bits >> static_cast<int>(c)) & 1u; }
};

// Points [previous end, end) of a pieced segment share the pool entry
// `entry` at the current offset; an offset's last piece ends at the
// segment's length, and the next offset's pieces follow.
struct BondPiece {
  std::uint32_t entry = 0;
  std::uint16_t end = 0;
};
static_assert(kMaxSegmentLength <= 65535, "a piece end is 16 bits");

struct BondCoefficients {
  // Deep tables, [table * stencil size + offset], per channel.
  std::vector<double> table[kChannelCount];
  // Shallow runs with per-bond arrays, [segment.coef + offset * segment.length + i], per channel.
  std::vector<double> shallow[kChannelCount];
  // Pieced runs: the pieces of every segment, and the pool of coefficients
  // they name, [entry * kChannelCount + channel]; entry 0 is the void bond
  // (every channel 0).
  std::vector<BondPiece> pieces;
  std::vector<double> pool;
  // Per segment and stencil offset, [segment index * stencil size + offset]:
  // the smallest critical extension of the segment's bonds at that offset,
  // for shallow segments (empty without damage).  No bond whose extension
  // stays below it can break, so their damage loop reads the critical
  // extensions only at offsets where a bond's extension exceeds it
  // (bond_traversal.hpp): per-bond arrays then stream a third fewer bytes
  // in a state-based force, half in a bond-based one.
  std::vector<double> critical_floor;
  std::size_t bytes() const;
};

// The explicit neighbour-list form of the same bonds (lattice.kernel =
// "neighbour_list", and the path for irregular point sets).
struct NeighbourList {
  std::vector<std::ptrdiff_t> point;  // grid index of each listed point
  std::vector<std::size_t> begin;     // bonds of point p: [begin[p], begin[p+1])
  std::vector<std::ptrdiff_t> neighbour;
  std::vector<double> xi_x, xi_y, length;
  std::vector<double> weight;             // w = nu V of the bond (damage index)
  std::vector<double> ch[kChannelCount];  // per listed bond, per channel (empty: not held)
  std::vector<int> offset;                // stencil offset of each listed bond
  std::vector<std::uint8_t> alive;        // per listed bond (bytes: points of one thread never share one)
  std::size_t bytes() const;
};

// How shallow segments hold their coefficients (lattice.shallow_bonds):
// pieces where they are on average at least a few points long, else arrays
// (Auto), or all one way (to measure, and to test that both agree).
enum class ShallowLayout { Auto, Pieces, Arrays };

struct BondSystem {
  Stencil stencil;
  ShallowLayout shallow_layout = ShallowLayout::Auto;
  std::vector<Segment> segments;
  ChannelSet channels;  // the channels held (coef and list)
  BondCoefficients coef;
  bool has_bond_state = false;       // alive bits exist (damage or pre-cracks)
  std::vector<std::uint64_t> alive;  // per segment, [segment.bits + offset * words + word]
  // Per segment, written by the damage loop: the force evaluations left
  // before the segment is tested against its critical floor again, once one
  // of its bonds came near its critical extension (0: tested).  It picks one
  // of two loops that give the same bits.  Empty without a critical floor.
  std::vector<std::uint8_t> near_critical;
  bool use_neighbour_list = false;
  NeighbourList list;
  std::vector<double> family_weight;  // per cell: sum of w over the initial family (theory.md §6)
  PointWeights weights;               // moment correction (theory.md §5.2), or empty
  std::size_t bond_count = 0;         // existing bonds, each direction counted
  std::size_t bond_state_bytes() const;
  std::size_t bond_data_bytes() const;
};

}  // namespace pdsim
