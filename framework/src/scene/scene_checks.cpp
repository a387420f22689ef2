#include "pdsim/scene/scene_checks.hpp"

#include <cmath>

#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/body_checks.hpp"
#include "pdsim/scene/lattice_checks.hpp"
#include "pdsim/util/file_name.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

constexpr double kMaxOrientationDeg = 1.0e6;

void check_shape(const Params& s, Diagnostics& diag) {
  const std::string shape = s.string("shape");
  if (shape == "rectangle") {
    const Vec2 lo = s.vec2("min"), hi = s.vec2("max");
    if (!(lo.x < hi.x && lo.y < hi.y)) s.error(diag, "max", "must exceed min in both x and y");
  } else if (shape == "polygon") {
    if (s.vec2s("vertices").size() < 3) s.error(diag, "vertices", "a polygon needs at least 3 vertices");
    check_polygon(s, diag);
  }
}

// A name that becomes a file name, or may one day (probes/<name>.csv;
// boundaries name energy.csv columns, cut-outs --set paths): one plain path
// segment, never a way out of the output directory.
// `array` is the dotted key of the array of tables: the entry's own path
// holds the bad name itself.
void check_file_name(const Params& p, const char* array, Diagnostics& diag) {
  if (!p.has("name")) return;
  const std::string name = p.string("name");
  const std::string why = file_name_problem(name);
  if (why.empty()) return;
  diag.error(p.where("name"), std::string("key '") + array + ".name': \"" + name.substr(0, 40) +
                                  (name.size() > 40 ? "...\" " : "\" ") + why + "; a name must be " + file_name_rule());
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
                                   registry.describe_library(*plugin) +
                                   ") failed while checking the scene: " + e.what());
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
  ctx.damage_critical_stretch = ctx.damage_enabled && root.table("damage").has("critical_stretch");
  ctx.has_microstructure = root.has("microstructure");
  ctx.surface_correction = root.table("corrections").string("surface");
  return ctx;
}

SceneSpecs check_scene(const Params& root, const SceneContext& ctx, const Registry& registry, Diagnostics& diag) {
  SceneSpecs specs;
  const Params body = root.table("body");
  check_shape(body, diag);
  for (const auto& c : body.tables("cutout")) {
    check_shape(c, diag);
    check_file_name(c, "body.cutout", diag);
  }
  for (const auto& b : root.tables("boundary")) {
    specs.boundaries.push_back(read_boundary_spec(b, diag));
    check_file_name(b, "boundary", diag);
  }
  for (const auto& p : root.table("output").tables("probe")) check_file_name(p, "output.probe", diag);
  if (root.has("damage")) {
    for (const auto& z : root.table("damage").tables("no_fail")) specs.no_fail.push_back(read_no_fail_spec(z, diag));
  }
  for (const auto& c : root.tables("crack")) {
    const Vec2 a = c.vec2("from"), b = c.vec2("to");
    if (a.x == b.x && a.y == b.y) c.error(diag, "to", "the crack segment has zero length");
  }
  check_lattice_points(root, ctx, specs, diag);
  if (!diag.has_errors()) warn_outside_body(root, ctx.spacing, diag);
  const Params material = root.table("material");
  // Beyond a million degrees an angle is a typo, and its sine a rounding
  // artefact (1e308 deg gave "bond constant -nan"); below, it is reduced
  // exactly with fmod when the model is built.
  if (material.has("orientation_deg") && !(std::abs(material.real("orientation_deg")) <= kMaxOrientationDeg)) {
    material.error(diag, "orientation_deg",
                   "value " + format_sig(material.real("orientation_deg")) +
                       " deg is beyond +-1e6 deg; give the angle "
                       "of the [100] axis from x, e.g. in [-180, 180]");
  }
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
  return specs;
}

}  // namespace pdsim
