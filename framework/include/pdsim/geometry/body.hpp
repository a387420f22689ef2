#pragma once
// The body: a shape minus cut-outs, and the pre-existing crack segments.
#include <memory>
#include <string>
#include <vector>

#include "pdsim/geometry/shape.hpp"

namespace pdsim {

struct CrackSegment {
  std::string name;
  Vec2 from, to;  // `to` is the tip inside the body
};

struct Cutout {
  std::string name;
  std::unique_ptr<Shape> shape;
};

class Body {
 public:
  static Body from_scene(const Params& root);

  bool contains(Vec2 p) const;
  Box bounds() const { return outer_->bounds(); }
  // Distance to the nearest cut-out boundary (infinity without cut-outs).
  double distance_to_cutouts(Vec2 p) const;
  const Shape& outer() const { return *outer_; }
  const std::vector<Cutout>& cutouts() const { return cutouts_; }
  const std::vector<CrackSegment>& cracks() const { return cracks_; }
  // Does the straight bond a-b cross a pre-existing crack?
  bool bond_crosses_crack(Vec2 a, Vec2 b) const;

 private:
  std::unique_ptr<Shape> outer_;
  std::vector<Cutout> cutouts_;
  std::vector<CrackSegment> cracks_;
};

}  // namespace pdsim
