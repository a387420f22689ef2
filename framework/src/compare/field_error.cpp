#include "pdsim/compare/field_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "pdsim/core/errors.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/output/probes.hpp"

namespace pdsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

}  // namespace

void ErrorSum::add(Vec2 u, Vec2 ref) {
  if (!finite(u) || !finite(ref)) {
    ++e_.skipped;
    return;
  }
  const double d = norm(u - ref), r = norm(ref);
  err2_ += d * d;
  ref2_ += r * r;
  e_.max_abs = std::max(e_.max_abs, d);
  e_.reference_max = std::max(e_.reference_max, r);
  e_.value_max = std::max(e_.value_max, norm(u));
  ++e_.points;
}

FieldError ErrorSum::result() const {
  FieldError e = e_;
  e.rel_l2 = ref2_ > 0.0 ? std::sqrt(err2_ / ref2_) : kNaN;
  return e;
}

FieldError field_error(const Model& m, const std::vector<double>& ux, const std::vector<double>& uy,
                       const std::vector<double>& ref_ux, const std::vector<double>& ref_uy) {
  ErrorSum sum;
  for (auto c : m.points) {
    if (m.grid.kind(c) == PointKind::Material) sum.add({ux[c], uy[c]}, {ref_ux[c], ref_uy[c]});
  }
  return sum.result();
}

FieldError field_error(const Model& m, const ReferenceSolution& ref) {
  return field_error(m, m.fields.ux, m.fields.uy, ref.ux, ref.uy);
}

std::vector<double> relative_error_field(const Model& m, const ReferenceSolution& ref) {
  const double scale = field_error(m, ref).reference_max;
  std::vector<double> out(m.grid.cells(), kNaN);
  for (auto c : m.points) {
    if (m.grid.kind(c) != PointKind::Material) continue;
    const double d = norm(Vec2{m.fields.ux[c], m.fields.uy[c]} - Vec2{ref.ux[c], ref.uy[c]});
    out[c] = scale > 0.0 ? d / scale : kNaN;
  }
  return out;
}

std::vector<ProbeLine> probe_lines(const Params& output) {
  std::vector<ProbeLine> lines;
  for (const auto& p : output.tables("probe")) {
    lines.push_back({p.string("name"), p.vec2("from"), p.vec2("to"), static_cast<int>(p.integer("points"))});
  }
  return lines;
}

ProbeError probe_error(const Model& m, const ReferenceSolution& ref, const ProbeLine& line) {
  const std::vector<double> none;
  const auto pd = sample_line(m.grid, m.fields.ux, m.fields.uy, none, line.from, line.to, line.points);
  const auto rf = sample_line(m.grid, ref.ux, ref.uy, none, line.from, line.to, line.points);
  double ex = 0.0, ey = 0.0, rx = 0.0, ry = 0.0;
  ProbeError e;
  e.name = line.name;
  for (std::size_t k = 0; k < pd.size(); ++k) {
    if (!finite({pd[k].ux, pd[k].uy}) || !finite({rf[k].ux, rf[k].uy})) {
      ++e.skipped;
      continue;
    }
    ex += (pd[k].ux - rf[k].ux) * (pd[k].ux - rf[k].ux);
    ey += (pd[k].uy - rf[k].uy) * (pd[k].uy - rf[k].uy);
    rx += rf[k].ux * rf[k].ux;
    ry += rf[k].uy * rf[k].uy;
    ++e.samples;
  }
  e.ux_rel_l2 = rx > 0.0 ? std::sqrt(ex / rx) : kNaN;
  e.uy_rel_l2 = ry > 0.0 ? std::sqrt(ey / ry) : kNaN;
  return e;
}

namespace {

// Column "ux_nm" -> ("ux", 1e-9); false for an unknown unit suffix.
bool split_column(const std::string& column, std::string& name, double& scale) {
  const std::size_t us = column.rfind('_');
  if (us == std::string::npos) return false;
  const std::string unit = column.substr(us + 1);
  name = column.substr(0, us);
  if (unit == "m")
    scale = 1.0;
  else if (unit == "mm")
    scale = 1e-3;
  else if (unit == "um")
    scale = 1e-6;
  else if (unit == "nm")
    scale = 1e-9;
  else
    return false;
  return true;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

PointReference read_reference_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the reference data");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file; expected a header x_um,y_um,ux_nm,uy_nm");
  const auto header = split_csv(line);
  const char* wanted[4] = {"x", "y", "ux", "uy"};
  int column[4] = {-1, -1, -1, -1};
  double scale[4] = {1, 1, 1, 1};
  for (std::size_t c = 0; c < header.size(); ++c) {
    std::string name;
    double s = 1.0;
    if (!split_column(header[c], name, s)) continue;
    for (int w = 0; w < 4; ++w) {
      if (name == wanted[w]) {
        column[w] = static_cast<int>(c);
        scale[w] = s;
      }
    }
  }
  for (int w = 0; w < 4; ++w) {
    if (column[w] < 0) {
      std::string msg = path;
      msg.append(":1: no column '")
          .append(wanted[w])
          .append("_<unit>' (unit m, mm, um or nm) in the header; expected e.g. x_um,y_um,ux_nm,uy_nm");
      throw InputError(msg);
    }
  }
  PointReference ref;
  ref.source = path;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split_csv(line);
    double v[4];
    for (int w = 0; w < 4; ++w) {
      const std::size_t c = static_cast<std::size_t>(column[w]);
      char* end = nullptr;
      v[w] = c < cells.size() ? std::strtod(cells[c].c_str(), &end) : kNaN;
      if (c >= cells.size() || end == cells[c].c_str() || *end != '\0') {
        throw InputError(path + ":" + std::to_string(lineno) + ": expected a number in column " +
                         std::to_string(c + 1) + " (" + header[c] + ")");
      }
      v[w] *= scale[w];
    }
    ref.points.push_back({v[0], v[1]});
    ref.u.push_back({v[2], v[3]});
  }
  if (ref.points.empty()) throw InputError(path + ": no data rows");
  return ref;
}

FieldError compare_at_points(const PointReference& ref, const std::function<Vec2(Vec2)>& u) {
  ErrorSum sum;
  for (std::size_t k = 0; k < ref.points.size(); ++k) sum.add(u(ref.points[k]), ref.u[k]);
  return sum.result();
}

FieldError compare_with_points(const Model& m, const PointReference& ref) {
  return compare_at_points(ref, [&](Vec2 p) {
    return Vec2{interpolate(m.grid, m.fields.ux, p), interpolate(m.grid, m.fields.uy, p)};
  });
}

FieldError compare_with_points(const Model& m, const ReferenceSolution& solution, const PointReference& ref) {
  if (solution.displacement_at) return compare_at_points(ref, solution.displacement_at);
  return compare_at_points(ref, [&](Vec2 p) {
    return Vec2{interpolate(m.grid, solution.ux, p), interpolate(m.grid, solution.uy, p)};
  });
}

namespace {

// Sorted distinct values of one coordinate, merged within a relative 1e-9
// of the coordinate range.
std::vector<double> grid_lines(const std::vector<Vec2>& p, bool x) {
  std::vector<double> v;
  for (const auto& q : p) v.push_back(x ? q.x : q.y);
  std::sort(v.begin(), v.end());
  const double tol = 1e-9 * (v.back() - v.front());
  std::vector<double> out;
  for (double a : v) {
    if (out.empty() || a - out.back() > tol) out.push_back(a);
  }
  return out;
}

std::size_t line_index(const std::vector<double>& lines, double a) {
  return static_cast<std::size_t>(
      std::lower_bound(lines.begin(), lines.end(), a - 1e-9 * (lines.back() - lines.front())) - lines.begin());
}

}  // namespace

FieldError compare_at_model_points(const Model& m, const PointReference& grid) {
  const std::vector<double> xs = grid_lines(grid.points, true), ys = grid_lines(grid.points, false);
  if (xs.size() < 2 || ys.size() < 2 || xs.size() * ys.size() != grid.points.size()) {
    throw InputError(grid.source + ": the reference points are not a full rectangular grid (" +
                     std::to_string(xs.size()) + " x " + std::to_string(ys.size()) + " lines, " +
                     std::to_string(grid.points.size()) + " points)");
  }
  std::vector<Vec2> u(grid.points.size(), Vec2{kNaN, kNaN});
  for (std::size_t k = 0; k < grid.points.size(); ++k) {
    u[line_index(ys, grid.points[k].y) * xs.size() + line_index(xs, grid.points[k].x)] = grid.u[k];
  }
  ErrorSum sum;
  for (auto c : m.points) {
    if (m.grid.kind(c) != PointKind::Material) continue;
    const Vec2 p = m.grid.position(c);
    const auto ix = std::upper_bound(xs.begin(), xs.end(), p.x) - xs.begin();
    const auto iy = std::upper_bound(ys.begin(), ys.end(), p.y) - ys.begin();
    Vec2 ref{kNaN, kNaN};
    if (ix >= 1 && iy >= 1 && static_cast<std::size_t>(ix) < xs.size() && static_cast<std::size_t>(iy) < ys.size()) {
      const std::size_t i = static_cast<std::size_t>(ix) - 1, j = static_cast<std::size_t>(iy) - 1;
      const double tx = (p.x - xs[i]) / (xs[i + 1] - xs[i]), ty = (p.y - ys[j]) / (ys[j + 1] - ys[j]);
      const Vec2 a = u[j * xs.size() + i], b = u[j * xs.size() + i + 1];
      const Vec2 c2 = u[(j + 1) * xs.size() + i], d = u[(j + 1) * xs.size() + i + 1];
      ref = {(1 - ty) * ((1 - tx) * a.x + tx * b.x) + ty * ((1 - tx) * c2.x + tx * d.x),
             (1 - ty) * ((1 - tx) * a.y + tx * b.y) + ty * ((1 - tx) * c2.y + tx * d.y)};
    }
    sum.add({m.fields.ux[c], m.fields.uy[c]}, ref);
  }
  return sum.result();
}

}  // namespace pdsim
