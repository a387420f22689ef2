#include "pdsim/scene/scene_checks.hpp"

#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/registry.hpp"

namespace pdsim {

namespace {

void check_shape(const Params& s, Diagnostics& diag) {
  const std::string shape = s.string("shape");
  if (shape == "rectangle") {
    const Vec2 lo = s.vec2("min"), hi = s.vec2("max");
    if (!(lo.x < hi.x && lo.y < hi.y)) s.error(diag, "max", "must exceed min in both x and y");
  } else if (shape == "polygon") {
    if (s.vec2s("vertices").size() < 3) s.error(diag, "vertices", "a polygon needs at least 3 vertices");
  }
}

void check_placement(const Params& p, Diagnostics& diag) {
  const bool side = p.has("side"), region = p.has("region");
  if (side == region) {
    p.error(diag, side ? "region" : "side", "give exactly one of 'side' and 'region'");
  }
  if (region) {
    const Params r = p.table("region");
    const Vec2 lo = r.vec2("min"), hi = r.vec2("max");
    if (!(lo.x <= hi.x && lo.y <= hi.y)) r.error(diag, "max", "must not be below min");
  }
}

void run_plugin_check(const Registry& registry, PluginKind kind, const std::string& name, const Params& params,
                      const SceneContext& ctx, Diagnostics& diag) {
  const RegisteredPlugin* plugin = registry.find(kind, name);
  if (!plugin || !plugin->descriptor.check) return;
  const PluginArgs args{params, ctx};
  try {
    plugin->descriptor.check(args, diag);
  } catch (const InputError& e) {
    for (const auto& m : e.messages()) diag.error(SourcePos{}, m);
  } catch (const std::exception& e) {
    diag.error(params.where(), std::string(kind_name(kind)) + " plugin '" + name + "' (" +
                                   registry.describe_library(*plugin) + ") failed while checking the scene: " + e.what());
  }
}

}  // namespace

SceneContext make_scene_context(const Params& root, const std::string& file) {
  SceneContext ctx;
  ctx.scene_file = file;
  const Params scene = root.table("scene");
  ctx.plane = scene.string("plane") == "strain" ? Plane::Strain : Plane::Stress;
  ctx.thickness = scene.real("thickness");
  const Params lattice = root.table("lattice");
  ctx.spacing = lattice.real("spacing");
  ctx.horizon_factor = lattice.real("horizon_factor");
  ctx.horizon = ctx.horizon_factor * ctx.spacing;
  ctx.damage_enabled = root.has("damage");
  ctx.has_microstructure = root.has("microstructure");
  ctx.root = root;
  return ctx;
}

void check_scene(const Params& root, const SceneContext& ctx, const Registry& registry, Diagnostics& diag) {
  const Params body = root.table("body");
  check_shape(body, diag);
  for (const auto& c : body.tables("cutout")) check_shape(c, diag);
  for (const auto& b : root.tables("boundary")) check_placement(b, diag);
  if (root.has("damage")) {
    for (const auto& z : root.table("damage").tables("no_fail")) check_placement(z, diag);
  }
  for (const auto& c : root.tables("crack")) {
    const Vec2 a = c.vec2("from"), b = c.vec2("to");
    if (a.x == b.x && a.y == b.y) c.error(diag, "to", "the crack segment has zero length");
  }
  const Params material = root.table("material");
  if (ctx.has_microstructure && material.has("orientation_deg")) {
    diag.warning("material.orientation_deg is ignored: [microstructure] assigns an orientation to every grain");
  }

  // The plugins' own cross-key rules.
  struct Section {
    const char* name;
    PluginKind kind;
  };
  const Section sections[] = {{"material", PluginKind::Material},
                              {"microstructure", PluginKind::Microstructure},
                              {"damage", PluginKind::Damage},
                              {"solver", PluginKind::Integrator},
                              {"reference", PluginKind::Reference}};
  for (const auto& s : sections) {
    if (!root.has(s.name)) continue;
    const Params p = root.table(s.name);
    run_plugin_check(registry, s.kind, p.string("type"), p, ctx, diag);
  }
  const Params corrections = root.table("corrections");
  run_plugin_check(registry, PluginKind::SurfaceCorrection, corrections.string("surface"), corrections, ctx, diag);
  run_plugin_check(registry, PluginKind::VolumeCorrection, corrections.string("volume"), corrections, ctx, diag);
}

}  // namespace pdsim
