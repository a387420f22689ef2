#pragma once
// The visibility rule of docs/theory.md §4: a bond whose segment x_k-x_j
// leaves the body (passes through a cut-out, or outside a non-convex
// outline) does not exist, even when both ends are in the body.  Otherwise
// a slot narrower than the horizon is bridged (a full-width 0.4 mm slot at
// delta = 0.6 mm kept 116 bonds across it and carried load: issue 18,
// item 5).  Such a bond never existed: unlike a pre-cracked one it does not
// count toward damage, and the family is without it.
//
// Cheap at set-up: only the bonds of points within a bond's reach of a
// cut-out, or of a polygon outline (the one outline that may be concave),
// are tested, each by samples along its segment.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdsim/geometry/body.hpp"
#include "pdsim/lattice/grid.hpp"
#include "pdsim/lattice/stencil.hpp"

namespace pdsim {

// Whether the open segment a-b stays in the body: no sample of it, at most
// `step` apart, lies in a cut-out, or inside the body's bounding box but
// outside its outline (the fictitious layers beyond the box are the body's
// continuation).  The ends are not tested.
bool segment_in_body(const Body& body, Vec2 a, Vec2 b, double step);

// The bonds (point k, stencil offset o) that the rule removes.
class HiddenBonds {
 public:
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }
  bool hidden(std::ptrdiff_t k, int o) const;
  bool visible(std::ptrdiff_t k, int o) const { return !hidden(k, o); }

  friend HiddenBonds find_hidden_bonds(const Body&, const Grid&, const Stencil&, const std::vector<std::ptrdiff_t>&);

 private:
  std::vector<unsigned char> cell_;  // per cell: it has a hidden bond
  std::vector<std::uint64_t> keys_;  // k * stencil size + o, sorted
  std::size_t n_ = 0;
};

// Hidden bonds between existing points of `g` (both directions).
HiddenBonds find_hidden_bonds(const Body& body, const Grid& g, const Stencil& st,
                              const std::vector<std::ptrdiff_t>& points);

}  // namespace pdsim
