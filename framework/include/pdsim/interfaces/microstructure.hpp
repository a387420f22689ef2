#pragma once
// Microstructure plugins (theory.md §9): grains and their orientations.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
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
  // On several ranks (docs/mpi.md "Subdomains") points holds this rank's
  // rows and its ghost rows, and points[owned_first, owned_end) are the
  // rows it owns: those of all ranks tile the lattice.  A choice made over
  // the points of the whole lattice (the seeds voronoi_sobol keeps) counts
  // over the owned points and adds the counts of every rank, element by
  // element, with sum_over_ranks, so that every rank makes the same
  // choice.  One process: every point is owned, sum_over_ranks is null.
  std::size_t owned_first = 0, owned_end = std::numeric_limits<std::size_t>::max();
  std::function<std::vector<double>(const std::vector<double>&)> sum_over_ranks;

  std::size_t owned_count() const { return std::min(owned_end, points.size()) - std::min(owned_first, points.size()); }
  const Vec2& owned(std::size_t k) const { return points[owned_first + k]; }
  std::vector<double> summed(std::vector<double> mine) const { return sum_over_ranks ? sum_over_ranks(mine) : mine; }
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
