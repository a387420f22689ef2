#include "pdsim/geometry/visibility.hpp"

#include <algorithm>
#include <cmath>

namespace pdsim {

bool segment_in_body(const Body& body, Vec2 a, Vec2 b, double step) {
  const Box box = body.bounds();
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(2, static_cast<int>(std::ceil(len / step)));
  for (int s = 1; s < n; ++s) {
    const double t = static_cast<double>(s) / n;
    const Vec2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    for (const auto& c : body.cutouts()) {
      if (c.shape->contains(p)) return false;
    }
    if (box.contains(p) && !body.outer().contains(p)) return false;
  }
  return true;
}

bool HiddenBonds::hidden(std::ptrdiff_t k, int o) const {
  if (keys_.empty() || !cell_[static_cast<std::size_t>(k)]) return false;
  return std::binary_search(keys_.begin(), keys_.end(),
                            static_cast<std::uint64_t>(k) * n_ + static_cast<std::uint64_t>(o));
}

HiddenBonds find_hidden_bonds(const Body& body, const Grid& g, const Stencil& st,
                              const std::vector<std::ptrdiff_t>& points) {
  HiddenBonds h;
  h.n_ = static_cast<std::size_t>(st.size());
  const bool concave_outline = body.outer().name() == "polygon";
  if (body.cutouts().empty() && !concave_outline) return h;
  double reach = 0.0;
  for (double l : st.length) reach = std::max(reach, l);
  // A sixteenth of a spacing: a slot must be at least that wide to hide a
  // bond (narrower ones remove no point either).
  const double step = g.dx() / 16.0;
  for (auto k : points) {
    const Vec2 xk = g.position(k);
    const bool near =
        body.distance_to_cutouts(xk) <= reach || (concave_outline && body.outer().distance_to_boundary(xk) <= reach);
    if (!near) continue;
    for (int o = 0; o < st.size(); ++o) {
      const auto j = k + st.lin[o];
      if (!g.exists(j)) continue;
      // Sampled from the lower cell to the higher, and recorded from both
      // ends: the rule is symmetric bit for bit, even when only one end is
      // near the cut-out.
      const bool in =
          k < j ? segment_in_body(body, xk, g.position(j), step) : segment_in_body(body, g.position(j), xk, step);
      if (in) continue;
      h.keys_.push_back(static_cast<std::uint64_t>(k) * h.n_ + static_cast<std::uint64_t>(o));
      h.keys_.push_back(static_cast<std::uint64_t>(j) * h.n_ + static_cast<std::uint64_t>(st.opposite[o]));
    }
  }
  std::sort(h.keys_.begin(), h.keys_.end());
  h.keys_.erase(std::unique(h.keys_.begin(), h.keys_.end()), h.keys_.end());
  if (!h.keys_.empty()) {
    h.cell_.assign(g.cells(), 0);
    for (auto key : h.keys_) h.cell_[key / h.n_] = 1;
  }
  return h;
}

}  // namespace pdsim
