#pragma once
// Microstructure plugins (theory.md §9): grains and their orientations.
#include <cstdint>
#include <string>
#include <vector>

#include "pdsim/geometry/shape.hpp"
#include "pdsim/plugin/plugin_api.hpp"

namespace pdsim {

struct MicrostructureInput {
  std::vector<Vec2> points;  // positions of all existing points
  Box bounds;                // of the body (without fictitious layers)
  double spacing = 0.0;
  double horizon = 0.0;
};

struct GrainMap {
  std::vector<int> grain;               // per input point, in [0, grains)
  std::vector<double> orientation_deg;  // per grain
  std::vector<Vec2> seeds;              // per grain (for reports), may be empty
};

class Microstructure : public PluginObject {
 public:
  virtual GrainMap generate(const MicrostructureInput& input) const = 0;
};

}  // namespace pdsim
