#pragma once
// The typed boundary layer of a scene (theory.md §8): what validation makes
// of [[boundary]] and [[damage.no_fail]], so that the model builder and the
// lattice checks read enums and numbers, never the words of the file.  An
// edge or a boundary type that has no enum value is an input error at its
// key, not a silent default.
#include <optional>
#include <string>
#include <vector>

#include "pdsim/core/diagnostics.hpp"
#include "pdsim/geometry/shape.hpp"
#include "pdsim/model/boundary.hpp"
#include "pdsim/params/params.hpp"

namespace pdsim {

const char* side_name(Side side);
std::optional<Side> side_from_name(const std::string& name);
std::optional<BoundaryType> boundary_type_from_name(const std::string& name);

// Where a condition acts: an edge of the body's box, or a box of points.
struct Placement {
  std::optional<Side> side;
  Box region{};  // as written; used when side is empty
};

struct BoundarySpec {
  std::string name;
  BoundaryType type = BoundaryType::Fixed;
  Placement at;
  int layers = 0;  // fictitious layers outside the edge (fixed and velocity; 0 for traction)
  bool constrain_x = false, constrain_y = false;
  Vec2 velocity{};  // Velocity
  Vec2 traction{};  // Traction (Pa)
  double ramp_time = 0.0;
  Params source;  // the [[boundary]] entry, for messages with file:line:col
  bool by_side() const { return at.side.has_value(); }
};

struct NoFailSpec {
  Placement at;
  double width = 0.0;                    // with a side: depth of the strip from that edge, m
  std::optional<double> width_horizons;  // or that depth in horizons
  Params source;
  // The depth in metres for a horizon delta.
  double depth(double delta) const { return width_horizons ? *width_horizons * delta : width; }
};

// The typed boundaries and no-fail zones of a validated scene.
struct SceneSpecs {
  std::vector<BoundarySpec> boundaries;
  std::vector<NoFailSpec> no_fail;
};

// Read one validated table each; problems (both or neither of side and
// region, a region whose max is below its min, an unknown side or type)
// go to `diag`.
BoundarySpec read_boundary_spec(const Params& boundary, Diagnostics& diag);
NoFailSpec read_no_fail_spec(const Params& zone, Diagnostics& diag);

// The deepest fictitious-layer request on each side (the model builder's
// lattice and the lattice checks lay out the same grid).
struct SideLayers {
  int left = 0, right = 0, bottom = 0, top = 0;
  int& of(Side side);
};
SideLayers deepest_layers(const std::vector<BoundarySpec>& boundaries);

}  // namespace pdsim
