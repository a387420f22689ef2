#include "pdsim/output/probes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pdsim/output/atomic_file.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

double interpolate(const Grid& g, const std::vector<double>& field, Vec2 p) {
  const double fx = (p.x - g.origin().x) / g.dx(), fy = (p.y - g.origin().y) / g.dx();
  // Rows of the whole lattice (a subdomain's grid starts at row0).
  int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fy));
  const int r0 = g.row0();
  auto inside = [&](int i, int j) { return g.inside(i, j - r0); };
  auto index = [&](int i, int j) { return g.index(i, j - r0); };
  // Stay on a cell whose four corners exist, moving by one toward the body
  // when p lies just outside the outermost points (linear extrapolation).
  auto corners_exist = [&](int i, int j) {
    return inside(i, j) && inside(i + 1, j + 1) && g.exists(index(i, j)) && g.exists(index(i + 1, j)) &&
           g.exists(index(i, j + 1)) && g.exists(index(i + 1, j + 1));
  };
  if (!corners_exist(i0, j0)) {
    int best_i = i0, best_j = j0;
    bool found = false;
    for (int dj = -1; dj <= 1 && !found; ++dj) {
      for (int di = -1; di <= 1 && !found; ++di) {
        if (corners_exist(i0 + di, j0 + dj)) {
          best_i = i0 + di;
          best_j = j0 + dj;
          found = true;
        }
      }
    }
    if (!found) {
      // Nearest existing point within one cell.
      const int ni = static_cast<int>(std::lround(fx)), nj = static_cast<int>(std::lround(fy));
      if (inside(ni, nj) && g.exists(index(ni, nj))) return field[index(ni, nj)];
      return std::nan("");
    }
    i0 = best_i;
    j0 = best_j;
  }
  const double t = fx - i0, s = fy - j0;
  if (t < -0.75 || t > 1.75 || s < -0.75 || s > 1.75) return std::nan("");
  return (1 - t) * (1 - s) * field[index(i0, j0)] + t * (1 - s) * field[index(i0 + 1, j0)] +
         (1 - t) * s * field[index(i0, j0 + 1)] + t * s * field[index(i0 + 1, j0 + 1)];
}

std::vector<ProbeSample> sample_line(const Grid& g, const std::vector<double>& ux, const std::vector<double>& uy,
                                     const std::vector<double>& damage, Vec2 from, Vec2 to, int points) {
  std::vector<ProbeSample> out;
  for (int k = 0; k < points; ++k) {
    const double t = points > 1 ? static_cast<double>(k) / (points - 1) : 0.0;
    const Vec2 p = from + t * (to - from);
    out.push_back(
        {p.x, p.y, interpolate(g, ux, p), interpolate(g, uy, p), damage.empty() ? 0.0 : interpolate(g, damage, p)});
  }
  return out;
}

void write_probe_csv(const std::filesystem::path& path, const std::vector<ProbeSample>& samples) {
  std::ostringstream os;
  os << "x,y,ux,uy,damage\n";
  for (const auto& s : samples) {
    os << format_real(s.x) << ',' << format_real(s.y) << ',' << format_real(s.ux) << ',' << format_real(s.uy) << ','
       << format_real(s.damage) << '\n';
  }
  write_file_atomic(path, os.str());
}

}  // namespace pdsim
