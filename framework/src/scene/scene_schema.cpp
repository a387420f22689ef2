#include "pdsim/scene/scene_schema.hpp"

namespace pdsim {

namespace {

void add_notch_keys(Schema& s, const char* size_doc) {
  s.vec2("center").with_unit("m").make_required().with_doc("centre of the base (the mouth of a notch on an edge)");
  s.real("size").with_unit("m").positive().make_required().with_doc(size_doc);
  s.string("opening")
      .one_of({"+x", "-x", "+y", "-y"})
      .with_default(std::string("+x"))
      .with_doc("direction from the base into the shape (into the body for a notch)");
}

Schema region_schema() {
  Schema r;
  r.vec2("min").with_unit("m").make_required().with_doc("lower-left corner");
  r.vec2("max").with_unit("m").make_required().with_doc("upper-right corner");
  return r;
}

// `side` or `region` selects points; shared by boundaries and no-fail zones.
void add_placement_keys(Schema& s) {
  s.string("side")
      .one_of({"left", "right", "top", "bottom"})
      .with_doc("edge of the body's bounding box the condition acts on");
  s.table("region", region_schema()).with_doc("box of points the condition acts on (instead of side)");
}

Schema boundary_variants() {
  Schema fixed;
  fixed.string_list("components")
      .one_of({"x", "y"})
      .with_default(std::vector<std::string>{"x", "y"})
      .with_doc("constrained displacement components ([\"x\"] makes a roller)");
  fixed.integer("layers")
      .at_least(0)
      .at_most(64)
      .with_default(std::int64_t{3})
      .with_doc("fictitious layers added outside the body (0: constrain the outermost body column)");

  Schema velocity;
  velocity.vec2("velocity").with_unit("m/s").make_required().with_doc("prescribed velocity of the layers");
  velocity.string_list("components")
      .one_of({"x", "y"})
      .with_default(std::vector<std::string>{"x", "y"})
      .with_doc("prescribed components");
  velocity.integer("layers")
      .at_least(0)
      .at_most(64)
      .with_default(std::int64_t{3})
      .with_doc("fictitious layers added outside the body (0: drive the outermost body column)");
  velocity.real("ramp_time")
      .with_unit("s")
      .at_least(0.0)
      .with_default(0.0)
      .with_doc(
          "the velocity rises linearly over this time, which avoids the stress wave of a sudden start (0: at once)");

  Schema traction;
  traction.vec2("traction")
      .with_unit("Pa")
      .make_required()
      .with_doc("traction on the edge, applied as body force traction/dx on the outermost column (theory.md §8)");
  traction.real("ramp_time")
      .with_unit("s")
      .at_least(0.0)
      .with_default(0.0)
      .with_doc("dynamics: the traction rises linearly over this time (0: applied at once)");

  Schema common;
  common.string("name").make_required().with_doc("name of this boundary (for --set and reports)");
  add_placement_keys(common);
  auto& d = common.discriminate_by("type", "kind of boundary condition");
  d.variants.emplace("fixed", std::move(fixed));
  d.variants.emplace("velocity", std::move(velocity));
  d.variants.emplace("traction", std::move(traction));
  return common;
}

Schema no_fail_schema() {
  Schema s;
  s.string("name").with_doc(
      "optional: names the zone, so that --set and studies can reach its keys (damage.no_fail.NAME.width)");
  add_placement_keys(s);
  s.real("width").with_unit("m").at_least(0.0).with_default(0.0).with_doc(
      "with side: depth of the strip measured from that edge (fictitious layers are always included)");
  s.real("width_horizons")
      .at_least(0.0)
      .with_doc("with side: the depth in horizons (delta) instead of metres, so that it follows delta in a study");
  return s;
}

Schema probe_schema() {
  Schema s;
  s.string("name").make_required().with_doc("file name: probes/<name>.csv");
  s.vec2("from").with_unit("m").make_required().with_doc("start of the line");
  s.vec2("to").with_unit("m").make_required().with_doc("end of the line");
  s.integer("points").at_least(2).at_most(1000000).with_default(std::int64_t{101}).with_doc("samples along the line");
  return s;
}

Schema build_scene_schema() {
  Schema root;

  Schema scene;
  scene.string("name").with_default(std::string("unnamed")).with_doc("title of the scene");
  scene.string("plane")
      .one_of({"stress", "strain"})
      .with_default(std::string("stress"))
      .with_doc("plane stress or plane strain");
  scene.real("thickness").with_unit("m").positive().make_required().with_doc("thickness h");
  root.table("scene", std::move(scene)).make_required().with_doc("what the scene is");

  Schema lattice;
  lattice.real("spacing").with_unit("m").positive().make_required().with_doc("lattice spacing dx");
  lattice.real("horizon_factor")
      .with_unit("1")
      .at_least(1.0)
      .at_most(20.0)
      .with_default(3.0)
      .with_doc("m: horizon delta = m * dx");
  lattice.string("kernel")
      .one_of({"stencil", "neighbour_list"})
      .with_default(std::string("stencil"))
      .with_doc("bond loop: shared offset stencil (fast) or explicit neighbour lists");
  lattice.string("shallow_bonds")
      .one_of({"auto", "pieces", "arrays"})
      .with_default(std::string("auto"))
      .with_doc(
          "stencil: coefficients of the bonds near surfaces and grain boundaries, from pieces of a "
          "per-class table or per-bond arrays (auto: per row segment, pieces where they average 16 points or more, "
          "which is faster there; pieces take the least memory)");
  root.table("lattice", std::move(lattice)).make_required().with_doc("discretisation");

  Schema body = shape_variants_schema(false);
  Schema cutout = shape_variants_schema(true);
  cutout.string("name").with_doc("name of the cut-out (for --set body.cutout.NAME.KEY=...)");
  body.table_array("cutout", std::move(cutout)).with_doc("notches and holes removed from the body");
  root.table("body", std::move(body)).make_required().with_doc("the body: a shape minus cut-outs");

  Schema crack;
  crack.string("name").with_doc("name of the crack");
  crack.vec2("from").with_unit("m").make_required().with_doc("start of the crack segment");
  crack.vec2("to").with_unit("m").make_required().with_doc("end of the crack segment (its tip)");
  root.table_array("crack", std::move(crack))
      .with_doc("pre-existing crack segments: every bond crossing one is broken from t = 0");

  Schema material;
  material.discriminate_by("type", "constitutive model").plugin_kind = "material";
  root.table("material", std::move(material)).make_required().with_doc("constitutive model");

  Schema micro;
  micro.real("grain_boundary_coefficient")
      .with_unit("1")
      .positive()
      .with_default(1.0)
      .with_doc("beta (GBC): critical stretch of grain-boundary bonds = beta * s0 (theory.md §6)");
  micro.discriminate_by("type", "microstructure generator").plugin_kind = "microstructure";
  root.table("microstructure", std::move(micro)).with_doc("grains; replaces material.orientation_deg");

  Schema damage;
  damage.table_array("no_fail", no_fail_schema()).with_doc("regions whose bonds never break");
  damage.real("cracked_threshold")
      .with_unit("1")
      .above(0.0)
      .at_most(1.0)
      .with_default(0.4)
      .with_doc("a point counts as cracked when its damage reaches this (theory.md §10)");
  damage.discriminate_by("type", "damage law").plugin_kind = "damage";
  root.table("damage", std::move(damage)).with_doc("bond failure; absent: no bond ever breaks");

  Schema corrections;
  corrections.string("surface")
      .naming_plugin("surface_correction")
      .with_default(std::string("moment"))
      .with_doc(
          "surface correction scheme: moment (every point exact for every homogeneous strain, theory.md §5.2), energy "
          "(the paper's method, theory.md §5.1) or none");
  corrections.string("volume")
      .naming_plugin("volume_correction")
      .with_default(std::string("partial_volume"))
      .with_doc("volume correction scheme (theory.md §4)");
  root.table("corrections", std::move(corrections)).with_doc("correction schemes").auto_create = true;

  root.table_array("boundary", boundary_variants()).with_doc("boundary conditions and loads (theory.md §8)");

  Schema solver;
  solver.discriminate_by("type", "time integrator or static solver").plugin_kind = "integrator";
  root.table("solver", std::move(solver)).make_required().with_doc("integrator or static solver");

  Schema output;
  output.string("directory").with_default(std::string("out")).with_doc("output directory (--out overrides)");
  output.integer("every")
      .at_least(0)
      .with_default(std::int64_t{100})
      .with_doc("dynamics: frame interval in steps (0: final frame only)");
  output.boolean("frames").with_default(true).with_doc("write VTK frames (.vtu + .pvd)");
  output.string_list("fields")
      .one_of({"displacement", "velocity", "damage", "grain", "orientation_deg", "force", "dilatation", "point_kind"})
      .with_default(std::vector<std::string>{"displacement", "velocity", "damage", "grain", "orientation_deg"})
      .with_doc(
          "point arrays in each frame; one the scene cannot use is not written (velocity in statics, damage "
          "without [damage], grain with one grain, orientation_deg for an isotropic material); units and "
          "meanings: docs/scenes.md");
  output.integer("energy_every")
      .at_least(0)
      .with_default(std::int64_t{0})
      .with_doc("dynamics: energy.csv interval in steps (0: about 200 rows per run)");
  output.integer("checkpoint_every")
      .at_least(0)
      .with_default(std::int64_t{0})
      .with_doc("dynamics: checkpoint interval in steps (0: none)");
  output.boolean("include_fictitious")
      .with_default(false)
      .with_doc("also write the fictitious boundary layers in the frames");
  output.boolean("picture").with_default(true).with_doc("write damage.png (dynamics with damage)");
  output.table_array("probe", probe_schema()).with_doc("fields sampled along lines: probes/<name>.csv");
  root.table("output", std::move(output)).with_doc("what is written").auto_create = true;

  Schema reference;
  auto& ref_type = reference.discriminate_by("type", "reference solver for pdsim compare");
  ref_type.plugin_kind = "reference";
  ref_type.default_variant = "fem";  // pdsim compare also uses fem when the table is absent
  root.table("reference", std::move(reference)).with_doc("reference solution (pdsim compare; default: type = \"fem\")");

  return root;
}

}  // namespace

Schema shape_variants_schema(bool for_cutout) {
  Schema rectangle;
  rectangle.vec2("min").with_unit("m").make_required().with_doc("lower-left corner");
  rectangle.vec2("max").with_unit("m").make_required().with_doc("upper-right corner");
  Schema square;
  add_notch_keys(square, "side length");
  Schema triangle;
  add_notch_keys(triangle, "height of the equilateral triangle");
  Schema semicircle;
  add_notch_keys(semicircle, "radius");
  Schema circle;
  circle.vec2("center").with_unit("m").make_required().with_doc("centre");
  circle.real("size").with_unit("m").positive().make_required().with_doc("radius");
  Schema polygon;
  polygon.vec2_list("vertices").with_unit("m").make_required().with_doc("corners in order (at least 3)");

  Schema s;
  auto& d = s.discriminate_by("shape", for_cutout ? "shape removed from the body" : "shape of the body");
  d.variants.emplace("rectangle", std::move(rectangle));
  d.variants.emplace("square", std::move(square));
  d.variants.emplace("triangle", std::move(triangle));
  d.variants.emplace("semicircle", std::move(semicircle));
  d.variants.emplace("circle", std::move(circle));
  d.variants.emplace("polygon", std::move(polygon));
  return s;
}

const Schema& scene_schema() {
  static const Schema schema = build_scene_schema();
  return schema;
}

}  // namespace pdsim
