#include "pdsim/geometry/body.hpp"

#include <algorithm>
#include <limits>

namespace pdsim {

Body Body::from_scene(const Params& root) {
  Body b;
  const Params body = root.table("body");
  b.outer_ = make_shape(body);
  int index = 0;
  for (const auto& c : body.tables("cutout")) {
    ++index;
    b.cutouts_.push_back({c.has("name") ? c.string("name") : "cutout" + std::to_string(index), make_shape(c)});
  }
  index = 0;
  for (const auto& c : root.tables("crack")) {
    ++index;
    b.cracks_.push_back(
        {c.has("name") ? c.string("name") : "crack" + std::to_string(index), c.vec2("from"), c.vec2("to")});
  }
  return b;
}

bool Body::contains(Vec2 p) const {
  if (!outer_->contains(p)) return false;
  for (const auto& c : cutouts_) {
    if (c.shape->contains(p)) return false;
  }
  return true;
}

double Body::distance_to_cutouts(Vec2 p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& c : cutouts_) d = std::min(d, c.shape->distance_to_boundary(p));
  return d;
}

bool Body::bond_crosses_crack(Vec2 a, Vec2 b) const {
  for (const auto& c : cracks_) {
    if (segments_intersect(a, b, c.from, c.to)) return true;
  }
  return false;
}

}  // namespace pdsim
