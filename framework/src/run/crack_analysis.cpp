#include "pdsim/run/crack_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdsim {

LatticeFrame LatticeFrame::of(const Grid& grid, int total_rows) {
  LatticeFrame f;
  f.nx = grid.nx();
  f.ny = total_rows;
  f.dx = grid.dx();
  f.origin = grid.origin();
  return f;
}

std::ptrdiff_t find_cell(const CellSet& set, std::int64_t id) {
  const auto it = std::lower_bound(set.begin(), set.end(), id);
  return it != set.end() && *it == id ? it - set.begin() : -1;
}

CellSet with_neighbours(const LatticeFrame& frame, const CellSet& set) {
  CellSet out;
  out.reserve(set.size() * 9);
  for (const auto id : set) {
    out.push_back(id);
    frame.for_each_neighbour(id, [&](std::int64_t n) { out.push_back(n); });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

int CellAnchors::at(std::int64_t id) const {
  const auto k = find_cell(cells, id);
  return k < 0 ? -1 : root[static_cast<std::size_t>(k)];
}

CrackPieces crack_pieces(const LatticeFrame& frame, const CellSet& cracked) {
  CrackPieces p;
  p.label.assign(cracked.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < cracked.size(); ++s) {
    if (p.label[s] >= 0) continue;
    const int id = p.count++;
    p.label[s] = id;
    stack.push_back(s);
    while (!stack.empty()) {
      const auto k = stack.back();
      stack.pop_back();
      frame.for_each_neighbour(cracked[k], [&](std::int64_t n) {
        const auto at = find_cell(cracked, n);
        if (at >= 0 && p.label[static_cast<std::size_t>(at)] < 0) {
          p.label[static_cast<std::size_t>(at)] = id;
          stack.push_back(static_cast<std::size_t>(at));
        }
      });
    }
  }
  return p;
}

std::vector<std::vector<int>> roots_of_pieces(const LatticeFrame& frame, const CellSet& cracked,
                                              const CrackPieces& pieces, const CellAnchors& anchors) {
  std::vector<std::vector<int>> roots(static_cast<std::size_t>(pieces.count));
  for (std::size_t s = 0; s < cracked.size(); ++s) {
    auto& mine = roots[static_cast<std::size_t>(pieces.label[s])];
    auto add = [&](std::int64_t id) {
      const int root = anchors.at(id);
      if (root >= 0) mine.push_back(root);
    };
    add(cracked[s]);
    frame.for_each_neighbour(cracked[s], add);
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

SeparatePieces separate_pieces(const LatticeFrame& frame, const CellSet& cracked, const CrackPieces& pieces,
                               const std::vector<std::vector<int>>& roots_of_pieces, const CellSet& excluded,
                               double min_extent) {
  const std::size_t n = static_cast<std::size_t>(pieces.count);
  std::vector<unsigned char> out(n, 0);  // touches the initial zone
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> x0(n, inf), x1(n, -inf), y0(n, inf), y1(n, -inf);
  for (std::size_t s = 0; s < cracked.size(); ++s) {
    const auto k = static_cast<std::size_t>(pieces.label[s]);
    if (contains(excluded, cracked[s])) out[k] = 1;
    const Vec2 p = frame.position(cracked[s]);
    x0[k] = std::min(x0[k], p.x);
    x1[k] = std::max(x1[k], p.x);
    y0[k] = std::min(y0[k], p.y);
    y1[k] = std::max(y1[k], p.y);
  }
  SeparatePieces result;
  for (std::size_t k = 0; k < n; ++k) {
    if (out[k] || !roots_of_pieces[k].empty()) continue;
    const double extent = std::hypot(x1[k] - x0[k], y1[k] - y0[k]);
    if (extent + 1e-12 * frame.dx < min_extent) continue;
    ++result.count;
    result.largest_extent = std::max(result.largest_extent, extent);
  }
  return result;
}

Centreline crack_centreline(const LatticeFrame& frame, const CellSet& in_crack) {
  Centreline line;
  if (in_crack.empty()) return line;
  int i0 = std::numeric_limits<int>::max(), i1 = std::numeric_limits<int>::min();
  for (const auto id : in_crack) {
    i0 = std::min(i0, frame.i_of(id));
    i1 = std::max(i1, frame.i_of(id));
  }
  const int j0 = frame.j_of(in_crack.front()), j1 = frame.j_of(in_crack.back());  // ids ascend by row
  line.rows_along_y = (j1 - j0) >= (i1 - i0);
  const int first = line.rows_along_y ? j0 : i0, last = line.rows_along_y ? j1 : i1;
  std::vector<double> sum(static_cast<std::size_t>(last - first + 1), 0.0);
  std::vector<CentrelineRow> rows(sum.size());
  for (auto& r : rows) {
    r.low = std::numeric_limits<double>::infinity();
    r.high = -r.low;
  }
  for (const auto id : in_crack) {
    const Vec2 p = frame.position(id);
    const int row = (line.rows_along_y ? frame.j_of(id) : frame.i_of(id)) - first;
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

namespace {
// The process zone over the grid's cells: cells within reach (in cells) of
// a cell of the crack.  Only crack cells within reach of rows [first_row,
// end_row] mark a cell those rows' faces read.
std::vector<unsigned char> process_zone(const Grid& g, int first_row, int end_row, const LatticeFrame& frame,
                                        const CellSet& in_crack, double zone_radius) {
  std::vector<unsigned char> zone(g.cells(), 0);
  const int reach = static_cast<int>(std::floor(zone_radius / g.dx() + 1e-9));
  const double r2 = (reach + 1e-9) * (reach + 1e-9);
  for (const auto id : in_crack) {
    const int ci = frame.i_of(id), cj = frame.j_of(id) - g.row0();
    if (cj < first_row - reach || cj > end_row + reach) continue;
    for (int dj = -reach; dj <= reach; ++dj) {
      for (int di = -reach; di <= reach; ++di) {
        if (di * di + dj * dj > r2 || !g.inside(ci + di, cj + dj)) continue;
        zone[static_cast<std::size_t>(g.index(ci + di, cj + dj))] = 1;
      }
    }
  }
  return zone;
}
}  // namespace

std::vector<BoundaryFace> process_zone_faces(const Grid& g, int first_row, int end_row, const std::vector<int>& grain,
                                             const std::vector<double>& orientation_deg, const LatticeFrame& frame,
                                             const CellSet& cracked, const CellSet& in_crack, double zone_radius) {
  std::vector<BoundaryFace> faces;
  if (grain.empty()) return faces;
  const std::vector<unsigned char> zone = process_zone(g, first_row, end_row, frame, in_crack, zone_radius);
  for (int j = first_row; j < end_row; ++j) {
    for (int i = 0; i < g.nx(); ++i) {
      const auto c = g.index(i, j);
      const auto s = static_cast<std::size_t>(c);
      if (!zone[s] || !g.exists(c)) continue;
      for (const std::ptrdiff_t n : {c + 1, c + g.stride()}) {  // each face once: right and up
        const auto m = static_cast<std::size_t>(n);
        if (!zone[m] || !g.exists(n) || grain[s] == grain[m]) continue;
        const double mis = cubic_misorientation_deg(orientation_deg[static_cast<std::size_t>(grain[s])],
                                                    orientation_deg[static_cast<std::size_t>(grain[m])]);
        faces.push_back({mis, contains(cracked, frame.id(g, c)) && contains(cracked, frame.id(g, n))});
      }
    }
  }
  return faces;
}

BoundaryMisorientation mean_misorientation(const std::vector<BoundaryFace>& faces) {
  BoundaryMisorientation b;
  double zone_sum = 0.0, cracked_sum = 0.0;
  for (const auto& f : faces) {
    ++b.zone_faces;
    zone_sum += f.misorientation_deg;
    if (f.cracked) {
      ++b.cracked_faces;
      cracked_sum += f.misorientation_deg;
    }
  }
  if (b.zone_faces) b.zone_mean = zone_sum / static_cast<double>(b.zone_faces);
  if (b.cracked_faces) b.cracked_mean = cracked_sum / static_cast<double>(b.cracked_faces);
  return b;
}

}  // namespace pdsim
