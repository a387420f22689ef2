#include "pdsim/scene/boundary_spec.hpp"

#include <algorithm>

namespace pdsim {

namespace {

constexpr struct {
  Side side;
  const char* name;
} kSides[] = {{Side::Left, "left"}, {Side::Right, "right"}, {Side::Bottom, "bottom"}, {Side::Top, "top"}};

// Exactly one of `side` and `region`; the region's corners in order.
Placement read_placement(const Params& p, Diagnostics& diag) {
  Placement at;
  const bool side = p.has("side"), region = p.has("region");
  if (side == region) p.error(diag, side ? "region" : "side", "give exactly one of 'side' and 'region'");
  if (region) {
    const Params r = p.table("region");
    at.region = Box{r.vec2("min"), r.vec2("max")};
    if (!(at.region.min.x <= at.region.max.x && at.region.min.y <= at.region.max.y)) {
      r.error(diag, "max", "must not be below min");
    }
  }
  if (side && !region) {
    at.side = side_from_name(p.string("side"));
    if (!at.side) {
      std::string msg = "'";  // appended: GCC 12 warns (-Wrestrict) on "'" + std::string
      msg.append(p.string("side")).append("' is not an edge (one of: left, right, bottom, top)");
      p.error(diag, "side", msg);
    }
  }
  return at;
}

}  // namespace

const char* side_name(Side side) {
  for (const auto& s : kSides) {
    if (s.side == side) return s.name;
  }
  return "?";
}

std::optional<Side> side_from_name(const std::string& name) {
  for (const auto& s : kSides) {
    if (name == s.name) return s.side;
  }
  return std::nullopt;
}

std::optional<BoundaryType> boundary_type_from_name(const std::string& name) {
  if (name == "fixed") return BoundaryType::Fixed;
  if (name == "velocity") return BoundaryType::Velocity;
  if (name == "traction") return BoundaryType::Traction;
  return std::nullopt;
}

BoundarySpec read_boundary_spec(const Params& b, Diagnostics& diag) {
  BoundarySpec spec;
  spec.source = b;
  spec.name = b.string("name");
  spec.at = read_placement(b, diag);
  const auto type = boundary_type_from_name(b.string("type"));
  if (!type) {
    b.error(diag, "type", "boundary type '" + b.string("type") + "' is not one of: fixed, velocity, traction");
    return spec;
  }
  spec.type = *type;
  if (spec.type == BoundaryType::Traction) {
    spec.traction = b.vec2("traction");
    spec.ramp_time = b.real("ramp_time");
    return spec;
  }
  spec.layers = static_cast<int>(b.integer("layers"));
  for (const auto& comp : b.strings("components")) (comp == "x" ? spec.constrain_x : spec.constrain_y) = true;
  if (spec.type == BoundaryType::Velocity) {
    spec.velocity = b.vec2("velocity");
    spec.ramp_time = b.real("ramp_time");
  }
  return spec;
}

NoFailSpec read_no_fail_spec(const Params& zone, Diagnostics& diag) {
  NoFailSpec spec;
  spec.source = zone;
  spec.at = read_placement(zone, diag);
  spec.width = zone.real("width");
  if (zone.has("width_horizons")) {
    spec.width_horizons = zone.real("width_horizons");
    if (!spec.at.side) zone.error(diag, "width_horizons", "a depth needs a side; a region is its own extent");
    if (spec.width != 0.0) zone.error(diag, "width_horizons", "give one of 'width' (m) and 'width_horizons'");
  }
  return spec;
}

int& SideLayers::of(Side side) {
  switch (side) {
    case Side::Left: return left;
    case Side::Right: return right;
    case Side::Bottom: return bottom;
    case Side::Top: break;
  }
  return top;
}

SideLayers deepest_layers(const std::vector<BoundarySpec>& boundaries) {
  SideLayers out;
  for (const auto& b : boundaries) {
    if (!b.by_side() || b.type == BoundaryType::Traction) continue;
    int& L = out.of(*b.at.side);
    L = std::max(L, b.layers);
  }
  return out;
}

}  // namespace pdsim
