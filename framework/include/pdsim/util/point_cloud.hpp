#pragma once
// Points with named arrays: what a frame (.vtu, pdsim/output/vtk_io.hpp)
// holds, and what a reference solver returns as its own discretisation.
// Plain data, so that plugins can fill one without the VTK writer.
#include <string>
#include <vector>

#include "pdsim/util/vec2.hpp"

namespace pdsim {

struct PointArray {
  std::string name;
  int components = 1;
  bool integer = false;
  std::vector<double> values;  // size points * components
  // Written beside the arrays as the field data "units", one line per array,
  // "name [unit]: meaning", so that a frame explains itself in ParaView.
  std::string unit;
  std::string meaning;
};

struct PointCloud {
  std::vector<Vec2> positions;
  std::vector<PointArray> arrays;
};

}  // namespace pdsim
