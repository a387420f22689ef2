#pragma once
// Reference-solver plugins (pdsim compare): a continuum solution of the same
// linear elastic problem as the PD scene, on the same geometry, boundary
// conditions and grain orientations.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "pdsim/plugin/plugin_api.hpp"
#include "pdsim/util/point_cloud.hpp"

namespace pdsim {

class Model;

struct ReferenceSolution {
  // Displacement at every cell of the model's grid (the PD points); NaN
  // where the reference has no value (void cells, fictitious layers).
  std::vector<double> ux, uy;
  // The solver's own discretisation for <out>/fem/*.vtu, with at least the
  // point array "displacement".
  PointCloud nodes;
  // The solver's own interpolation of its displacement at any point of the
  // body ({ux, uy}; NaN outside), e.g. for data given at other points than
  // the lattice (the CalculiX CSV nodes).  May be empty.  Its code lives in
  // the plugin library: call it only while the registry that loaded the
  // plugin exists.
  std::function<Vec2(Vec2)> displacement_at;
  std::size_t dofs = 0;
  double wall_seconds = 0.0;
  std::vector<std::pair<std::string, double>> figures;  // solver facts for compare.json
};

class ReferenceSolver : public PluginObject {
 public:
  // Throws InputError when the scene is not a static linear elastic problem
  // the solver can represent (e.g. velocity boundaries).
  virtual ReferenceSolution solve(const Model& model) const = 0;
};

}  // namespace pdsim
