#pragma once
// Fields sampled along a line (probes/<name>.csv: x,y,ux,uy,damage),
// interpolated bilinearly between lattice points.
#include <filesystem>
#include <string>
#include <vector>

#include "pdsim/lattice/grid.hpp"

namespace pdsim {

struct ProbeSample {
  double x, y, ux, uy, damage;
};

// Bilinear interpolation of a cell field at p; linear extrapolation up to
// half a cell beyond the outermost points; NaN where no point is near.
double interpolate(const Grid& grid, const std::vector<double>& field, Vec2 p);

std::vector<ProbeSample> sample_line(const Grid& grid, const std::vector<double>& ux, const std::vector<double>& uy,
                                     const std::vector<double>& damage, Vec2 from, Vec2 to, int points);
void write_probe_csv(const std::filesystem::path& path, const std::vector<ProbeSample>& samples);

}  // namespace pdsim
