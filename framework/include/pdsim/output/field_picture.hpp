#pragma once
// A picture of a scalar field on the lattice (damage.png, error maps, grain
// maps): one coloured block per point, a colour bar and a title.
#include <filesystem>
#include <string>
#include <vector>

#include "pdsim/lattice/grid.hpp"

namespace pdsim {

struct FieldPicture {
  std::string title;
  std::string label;  // colour-bar label
  double vmin = 0.0, vmax = 1.0;
  bool signed_map = false;                // diverging map around the centre of [vmin, vmax]
  int max_width = 900, max_height = 700;  // of the plot area, pixels
};

// values: per grid cell; only `points` are drawn.  Throws OutputError.
void write_field_png(const std::filesystem::path& path, const Grid& grid, const std::vector<double>& values,
                     const std::vector<std::ptrdiff_t>& points, const FieldPicture& picture);

}  // namespace pdsim
