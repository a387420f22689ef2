#include "pdsim/run/crack_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdsim {

namespace {
// The 8 neighbours of a cell; the grid's pad (one stencil radius, at least
// one cell) keeps them inside the arrays.
template <class F>
void for_each_neighbour(const Grid& g, std::ptrdiff_t c, F&& f) {
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (di || dj) f(c + di + dj * g.stride());
    }
  }
}
}  // namespace

CrackPieces crack_pieces(const Grid& g, const std::vector<unsigned char>& cracked) {
  CrackPieces p;
  p.label.assign(g.cells(), -1);
  std::vector<std::ptrdiff_t> stack;
  for (std::size_t s = 0; s < g.cells(); ++s) {
    const auto start = static_cast<std::ptrdiff_t>(s);
    if (!cracked[s] || !g.exists(start) || p.label[s] >= 0) continue;
    const int id = p.count++;
    p.label[s] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      for_each_neighbour(g, c, [&](std::ptrdiff_t n) {
        if (cracked[n] && g.exists(n) && p.label[n] < 0) {
          p.label[n] = id;
          stack.push_back(n);
        }
      });
    }
  }
  return p;
}

std::vector<std::vector<int>> roots_of_pieces(const Grid& g, const CrackPieces& pieces,
                                              const std::vector<int>& anchor) {
  std::vector<std::vector<int>> roots(static_cast<std::size_t>(pieces.count));
  auto add = [&](int piece, int root) {
    if (root >= 0) roots[static_cast<std::size_t>(piece)].push_back(root);
  };
  for (std::size_t s = 0; s < g.cells(); ++s) {
    const int piece = pieces.label[s];
    if (piece < 0) continue;
    const auto c = static_cast<std::ptrdiff_t>(s);
    add(piece, anchor[s]);
    for_each_neighbour(g, c, [&](std::ptrdiff_t n) { add(piece, anchor[static_cast<std::size_t>(n)]); });
  }
  for (auto& r : roots) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  return roots;
}

bool cracks_linked(const std::vector<std::vector<int>>& roots_of_pieces) {
  return std::any_of(roots_of_pieces.begin(), roots_of_pieces.end(),
                     [](const std::vector<int>& r) { return r.size() >= 2; });
}

SeparatePieces separate_pieces(const Grid& g, const CrackPieces& pieces,
                               const std::vector<std::vector<int>>& roots_of_pieces,
                               const std::vector<unsigned char>& excluded, double min_extent) {
  const std::size_t n = static_cast<std::size_t>(pieces.count);
  std::vector<unsigned char> out(n, 0);  // touches the initial zone
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> x0(n, inf), x1(n, -inf), y0(n, inf), y1(n, -inf);
  for (std::size_t s = 0; s < g.cells(); ++s) {
    const int piece = pieces.label[s];
    if (piece < 0) continue;
    const auto k = static_cast<std::size_t>(piece);
    if (excluded[s]) out[k] = 1;
    const Vec2 p = g.position(static_cast<std::ptrdiff_t>(s));
    x0[k] = std::min(x0[k], p.x);
    x1[k] = std::max(x1[k], p.x);
    y0[k] = std::min(y0[k], p.y);
    y1[k] = std::max(y1[k], p.y);
  }
  SeparatePieces result;
  for (std::size_t k = 0; k < n; ++k) {
    if (out[k] || !roots_of_pieces[k].empty()) continue;
    const double extent = std::hypot(x1[k] - x0[k], y1[k] - y0[k]);
    if (extent + 1e-12 * g.dx() < min_extent) continue;
    ++result.count;
    result.largest_extent = std::max(result.largest_extent, extent);
  }
  return result;
}

Centreline crack_centreline(const Grid& g, const std::vector<unsigned char>& in_crack) {
  Centreline line;
  int i0 = std::numeric_limits<int>::max(), i1 = std::numeric_limits<int>::min(), j0 = i0, j1 = i1;
  for (std::size_t s = 0; s < g.cells(); ++s) {
    if (!in_crack[s]) continue;
    const auto c = static_cast<std::ptrdiff_t>(s);
    i0 = std::min(i0, g.i_of(c));
    i1 = std::max(i1, g.i_of(c));
    j0 = std::min(j0, g.j_of(c));
    j1 = std::max(j1, g.j_of(c));
  }
  if (i1 < i0) return line;
  line.rows_along_y = (j1 - j0) >= (i1 - i0);
  const int first = line.rows_along_y ? j0 : i0, last = line.rows_along_y ? j1 : i1;
  std::vector<double> sum(static_cast<std::size_t>(last - first + 1), 0.0);
  std::vector<CentrelineRow> rows(sum.size());
  for (auto& r : rows) {
    r.low = std::numeric_limits<double>::infinity();
    r.high = -r.low;
  }
  for (std::size_t s = 0; s < g.cells(); ++s) {
    if (!in_crack[s]) continue;
    const auto c = static_cast<std::ptrdiff_t>(s);
    const Vec2 p = g.position(c);
    const int row = (line.rows_along_y ? g.j_of(c) : g.i_of(c)) - first;
    const double across = line.rows_along_y ? p.x : p.y;
    auto& r = rows[static_cast<std::size_t>(row)];
    r.at = line.rows_along_y ? p.y : p.x;
    sum[static_cast<std::size_t>(row)] += across;
    r.low = std::min(r.low, across);
    r.high = std::max(r.high, across);
    ++r.points;
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].points == 0) continue;
    rows[k].centre = sum[k] / rows[k].points;
    line.rows.push_back(rows[k]);
  }
  return line;
}

double centreline_deviation(const Centreline& line, double reference) {
  if (line.rows.empty()) return 0.0;
  double s = 0.0;
  for (const auto& r : line.rows) s += (r.centre - reference) * (r.centre - reference);
  return std::sqrt(s / static_cast<double>(line.rows.size()));
}

double cubic_misorientation_deg(double a_deg, double b_deg) {
  const double d = std::fmod(std::fabs(a_deg - b_deg), 90.0);
  return std::min(d, 90.0 - d);
}

BoundaryMisorientation boundary_misorientation(const Grid& g, const std::vector<int>& grain,
                                               const std::vector<double>& orientation_deg,
                                               const std::vector<unsigned char>& cracked,
                                               const std::vector<unsigned char>& in_crack, double zone_radius) {
  BoundaryMisorientation b;
  if (grain.empty()) return b;
  // The process zone: cells within zone_radius of a cell of the crack.
  std::vector<unsigned char> zone(g.cells(), 0);
  const int reach = static_cast<int>(std::floor(zone_radius / g.dx() + 1e-9));
  const double r2 = (reach + 1e-9) * (reach + 1e-9);
  for (std::size_t s = 0; s < g.cells(); ++s) {
    if (!in_crack[s]) continue;
    const auto c = static_cast<std::ptrdiff_t>(s);
    const int ci = g.i_of(c), cj = g.j_of(c);
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
        if (di * di + dj * dj > r2 || !g.inside(ci + di, cj + dj)) continue;
        zone[static_cast<std::size_t>(g.index(ci + di, cj + dj))] = 1;
      }
    }
  }
  double zone_sum = 0.0, cracked_sum = 0.0;
  for (std::size_t s = 0; s < g.cells(); ++s) {
    const auto c = static_cast<std::ptrdiff_t>(s);
    if (!zone[s] || !g.exists(c)) continue;
    for (const std::ptrdiff_t n : {c + 1, c + g.stride()}) {  // each face once: right and up
      const auto m = static_cast<std::size_t>(n);
      if (!zone[m] || !g.exists(n) || grain[s] == grain[m]) continue;
      const double mis = cubic_misorientation_deg(orientation_deg[static_cast<std::size_t>(grain[s])],
                                                  orientation_deg[static_cast<std::size_t>(grain[m])]);
      ++b.zone_faces;
      zone_sum += mis;
      if (cracked[s] && cracked[m]) {
        ++b.cracked_faces;
        cracked_sum += mis;
      }
    }
  }
  if (b.zone_faces) b.zone_mean = zone_sum / static_cast<double>(b.zone_faces);
  if (b.cracked_faces) b.cracked_mean = cracked_sum / static_cast<double>(b.cracked_faces);
  return b;
}

}  // namespace pdsim
