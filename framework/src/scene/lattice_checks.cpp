#include "pdsim/scene/lattice_checks.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "pdsim/core/errors.hpp"
#include "pdsim/geometry/body.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

// The body's cells of the lattice as the model builder lays it out
// (docs/theory.md §4): point (i, j) of the body sits at origin + (L + i) dx,
// origin = box.min + (1/2 - L) dx, L the fictitious layers on that side.
// The same arithmetic, so that a point on a shape's edge falls the same way.
struct BodyLattice {
  Box box;
  double dx = 1.0;
  int nx = 0, ny = 0;
  int left = 0, bottom = 0;
  Vec2 position(int i, int j) const {
    const double ox = box.min.x + (0.5 - left) * dx, oy = box.min.y + (0.5 - bottom) * dx;
    return {ox + (left + i) * dx, oy + (bottom + j) * dx};
  }
};

enum class Scan { Found, None, Skipped };

// Whether a body cell in the index window of `window` satisfies `in`.
Scan find_point(const BodyLattice& l, const Box& window, const std::function<bool(Vec2)>& in) {
  const double x0 = l.box.min.x + 0.5 * l.dx, y0 = l.box.min.y + 0.5 * l.dx;
  // One cell of margin each way: the exact test below decides.
  const double ilo = std::max(0.0, std::floor((window.min.x - x0) / l.dx) - 1.0);
  const double ihi = std::min(l.nx - 1.0, std::ceil((window.max.x - x0) / l.dx) + 1.0);
  const double jlo = std::max(0.0, std::floor((window.min.y - y0) / l.dx) - 1.0);
  const double jhi = std::min(l.ny - 1.0, std::ceil((window.max.y - y0) / l.dx) + 1.0);
  if (!(ilo <= ihi && jlo <= jhi)) return Scan::None;
  if ((ihi - ilo + 1.0) * (jhi - jlo + 1.0) > kMaxLatticeScan) return Scan::Skipped;
  for (int j = static_cast<int>(jlo); j <= static_cast<int>(jhi); ++j) {
    for (int i = static_cast<int>(ilo); i <= static_cast<int>(ihi); ++i) {
      if (in(l.position(i, j))) return Scan::Found;
    }
  }
  return Scan::None;
}

// A region entirely inside the body's box, where no fictitious point lies:
// it selects points only if a body cell lies in it.
void check_region(const BodyLattice& l, const Body& body, const Box& region, const Params& owner, double slack,
                  const std::string& what, Diagnostics& diag) {
  const Box box{{region.min.x - slack, region.min.y - slack}, {region.max.x + slack, region.max.y + slack}};
  const bool inside_box =
      box.min.x >= l.box.min.x && box.min.y >= l.box.min.y && box.max.x <= l.box.max.x && box.max.y <= l.box.max.y;
  if (!inside_box) return;
  const auto in = [&](Vec2 p) { return box.contains(p) && body.contains(p); };
  if (find_point(l, box, in) == Scan::None) owner.error(diag, "region", what);
}

}  // namespace

void check_lattice_points(const Params& root, const SceneContext& ctx, const SceneSpecs& specs, Diagnostics& diag) {
  if (diag.has_errors()) return;
  Body body;
  try {
    body = Body::from_scene(root);
  } catch (const InputError&) {
    return;  // reported where the shapes are checked
  }
  BodyLattice l;
  l.box = body.bounds();
  l.dx = ctx.spacing;
  const double cells_x = (l.box.max.x - l.box.min.x) / l.dx, cells_y = (l.box.max.y - l.box.min.y) / l.dx;
  const Params lattice = root.table("lattice");
  if (!(cells_x * cells_y < 2.0e9)) return;  // the model builder names the count
  l.nx = std::max(1, static_cast<int>(std::ceil(cells_x - 1e-9)));
  l.ny = std::max(1, static_cast<int>(std::ceil(cells_y - 1e-9)));
  const SideLayers layers = deepest_layers(specs.boundaries);  // as build_lattice
  l.left = layers.left;
  l.bottom = layers.bottom;

  const auto in_body = [&](Vec2 p) { return body.contains(p); };
  const Scan any = find_point(l, l.box, in_body);
  if (any == Scan::None) {
    const auto in_outline = [&](Vec2 p) { return body.outer().contains(p); };
    if (!body.cutouts().empty() && find_point(l, l.box, in_outline) == Scan::Found) {
      root.table("body").error(diag, "cutout",
                               "the cut-outs remove every lattice point of the body; make them smaller or move them");
    } else {
      lattice.error(diag, "spacing",
                    "the body holds no lattice point: the spacing " + format_sig(l.dx, 3) +
                        " m is not below the body's " +
                        format_sig(std::min(l.box.max.x - l.box.min.x, l.box.max.y - l.box.min.y), 3) +
                        " m extent; decrease the spacing");
    }
    return;
  }

  for (const auto& b : specs.boundaries) {
    if (b.by_side()) continue;
    check_region(l, body, b.at.region, b.source, 1e-9 * l.dx, "boundary '" + b.name + "' selects no points", diag);
  }
  for (const auto& z : specs.no_fail) {
    if (!z.at.side) check_region(l, body, z.at.region, z.source, 0.0, "this no-fail region holds no points", diag);
  }
}

}  // namespace pdsim
