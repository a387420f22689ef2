#include "pdsim/geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdsim {

namespace {

Vec2 direction(const std::string& opening) {
  if (opening == "-x") return {-1, 0};
  if (opening == "+y") return {0, 1};
  if (opening == "-y") return {0, -1};
  return {1, 0};
}

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

}  // namespace

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}

Polygon::Polygon(std::vector<Vec2> vertices, Vec2 root, std::string name)
    : v_(std::move(vertices)), root_(root), name_(std::move(name)) {}

bool Polygon::contains(Vec2 p) const {
  // Even-odd rule; points exactly on an edge count as inside.
  bool inside = false;
  const std::size_t n = v_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = v_[i], b = v_[j];
    if (orient(a, b, p) == 0 && on_segment(a, b, p)) return true;
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

double Polygon::distance_to_boundary(Vec2 p) const {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++)
    d = std::min(d, distance_to_segment(p, v_[j], v_[i]));
  return d;
}

Box Polygon::bounds() const {
  Box b{v_.front(), v_.front()};
  for (const auto& v : v_) {
    b.min = {std::min(b.min.x, v.x), std::min(b.min.y, v.y)};
    b.max = {std::max(b.max.x, v.x), std::max(b.max.y, v.y)};
  }
  return b;
}

Disc::Disc(Vec2 center, double radius, bool half, Vec2 opening) : c_(center), r_(radius), half_(half), d_(opening) {}

bool Disc::contains(Vec2 p) const {
  const Vec2 q = p - c_;
  if (dot(q, q) > r_ * r_) return false;
  return !half_ || dot(q, d_) >= 0.0;
}

double Disc::distance_to_boundary(Vec2 p) const {
  const Vec2 q = p - c_;
  const double r = norm(q);
  if (!half_) return std::abs(r - r_);
  const Vec2 t{-d_.y, d_.x};
  double d = distance_to_segment(p, c_ - r_ * t, c_ + r_ * t);  // the straight edge
  // The arc: the nearest point of the full circle if it lies on the half.
  if (r > 0 && dot(q, d_) >= 0) {
    d = std::min(d, std::abs(r - r_));
  } else {
    d = std::min({d, norm(p - (c_ - r_ * t)), norm(p - (c_ + r_ * t))});
  }
  return d;
}

Box Disc::bounds() const {
  Box b{{c_.x - r_, c_.y - r_}, {c_.x + r_, c_.y + r_}};
  if (half_) {
    if (d_.x > 0) b.min.x = c_.x;
    if (d_.x < 0) b.max.x = c_.x;
    if (d_.y > 0) b.min.y = c_.y;
    if (d_.y < 0) b.max.y = c_.y;
  }
  return b;
}

Vec2 Disc::root() const {
  return half_ ? c_ + r_ * d_ : c_;
}

std::unique_ptr<Shape> make_shape(const Params& p) {
  const std::string shape = p.string("shape");
  if (shape == "rectangle") {
    const Vec2 lo = p.vec2("min"), hi = p.vec2("max");
    return std::make_unique<Polygon>(std::vector<Vec2>{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, 0.5 * (lo + hi),
                                     "rectangle");
  }
  if (shape == "polygon") {
    const auto v = p.vec2s("vertices");
    Vec2 c{};
    for (const auto& x : v) c = c + (1.0 / static_cast<double>(v.size())) * x;
    return std::make_unique<Polygon>(v, c, "polygon");
  }
  if (shape == "circle") return std::make_unique<Disc>(p.vec2("center"), p.real("size"), false, Vec2{1, 0});
  const Vec2 c = p.vec2("center");
  const double b = p.real("size");
  const Vec2 d = direction(p.string("opening"));
  const Vec2 t{-d.y, d.x};
  if (shape == "semicircle") return std::make_unique<Disc>(c, b, true, d);
  if (shape == "square") {
    return std::make_unique<Polygon>(
        std::vector<Vec2>{c - (0.5 * b) * t, c - (0.5 * b) * t + b * d, c + (0.5 * b) * t + b * d, c + (0.5 * b) * t},
        c + b * d, "square");
  }
  // Equilateral triangle of height b: base width 2 b / sqrt(3), apex at c + b d.
  const double half_base = b / std::sqrt(3.0);
  return std::make_unique<Polygon>(std::vector<Vec2>{c - half_base * t, c + b * d, c + half_base * t}, c + b * d,
                                   "triangle");
}

}  // namespace pdsim
