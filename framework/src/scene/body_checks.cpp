#include "pdsim/scene/body_checks.hpp"

#include <algorithm>
#include <cmath>

#include "pdsim/core/errors.hpp"
#include "pdsim/geometry/body.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

// Samples along a segment, about one per lattice spacing (at most 10^4).
std::vector<Vec2> samples(Vec2 a, Vec2 b, double spacing, int at_least) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double wanted = spacing > 0 ? len / spacing : 0.0;
  const int n =
      static_cast<int>(std::clamp(std::isfinite(wanted) ? wanted : 1.0e4, static_cast<double>(at_least), 1.0e4));
  std::vector<Vec2> out;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
  return out;
}

std::string label(const Params& p, const char* kind, std::size_t index) {
  return std::string(kind) + " '" + (p.has("name") ? p.string("name") : std::to_string(index + 1)) + "'";
}

}  // namespace

std::pair<int, int> polygon_crossing(const std::vector<Vec2>& v) {
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) return {i, j};
    }
  }
  return {-1, -1};
}

void check_polygon(const Params& shape, Diagnostics& diag) {
  if (shape.string("shape") != "polygon") return;
  const auto v = shape.vec2s("vertices");
  if (v.size() < 3) return;  // reported by the shape check
  const auto [i, j] = polygon_crossing(v);
  if (i < 0) return;
  const auto n = v.size();
  auto edge = [&](int e) {
    const Vec2 a = v[static_cast<std::size_t>(e)], b = v[(static_cast<std::size_t>(e) + 1) % n];
    std::string text = "(";
    text.append(format_sig(a.x)).append(", ").append(format_sig(a.y)).append(")-(");
    text.append(format_sig(b.x)).append(", ").append(format_sig(b.y)).append(")");
    return text;
  };
  shape.error(diag, "vertices",
              "the polygon crosses itself: edge " + std::to_string(i + 1) + " " + edge(i) + " meets edge " +
                  std::to_string(j + 1) + " " + edge(j) + "; list the corners in order around the outline");
}

void warn_outside_body(const Params& root, double spacing, Diagnostics& diag) {
  Body body;
  try {
    body = Body::from_scene(root);
  } catch (const InputError&) {
    return;
  }
  const auto cracks = root.tables("crack");
  for (std::size_t k = 0; k < cracks.size(); ++k) {
    const auto pts = samples(cracks[k].vec2("from"), cracks[k].vec2("to"), spacing, 16);
    if (std::none_of(pts.begin(), pts.end(), [&](Vec2 p) { return body.contains(p); })) {
      diag.warning(cracks[k].where("from").str() + ": " + label(cracks[k], "crack", k) +
                   " lies entirely outside the body, so it breaks no bond");
    }
  }
  const auto probes = root.table("output").tables("probe");
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const auto pts = samples(probes[k].vec2("from"), probes[k].vec2("to"), spacing, 16);
    const auto out = std::count_if(pts.begin(), pts.end(), [&](Vec2 p) { return !body.contains(p); });
    if (out > 0) {
      diag.warning(probes[k].where("from").str() + ": " + label(probes[k], "probe", k) + " leaves the body (" +
                   std::to_string(100 * out / static_cast<long>(pts.size())) +
                   " % of the line); its rows there are extrapolated from the nearest points or nan");
    }
  }
}

}  // namespace pdsim
