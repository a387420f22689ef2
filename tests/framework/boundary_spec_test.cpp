// The typed boundary layer (scene/boundary_spec.hpp): validation turns
// [[boundary]] and [[damage.no_fail]] into enums and numbers, an edge or a
// type without an enum value is an input error at its key, and plugins get
// the facts of other sections through SceneContext, never the whole scene.
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/params/toml_params.hpp"
#include "pdsim/scene/boundary_spec.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/scene/toml_text.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

std::string all_errors(const Diagnostics& diag) {
  std::string out;
  for (const auto& e : diag.errors()) out.append(e.str()).append("\n");
  return out;
}

// Every error a typed reader (read_boundary_spec, read_no_fail_spec) finds in
// one table given as TOML text, placed at `key`.
template <class Reader>
std::string errors_reading(Reader read, const std::string& text, const std::string& key) {
  const toml::table t = parse_toml_text(text, "test.toml");
  Diagnostics diag;
  read(params_from_toml(&t, &t, key, "test.toml"), diag);
  return all_errors(diag);
}

TEST(TypedBoundaries, TheTinySceneGivesEnumsAndNumbers) {
  const Scene scene = scene_from_text(tiny_scene());
  const auto& b = scene.boundaries();
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].name, "clamp");
  EXPECT_EQ(b[0].type, BoundaryType::Fixed);
  EXPECT_EQ(b[0].at.side, Side::Left);
  EXPECT_EQ(b[0].layers, 3);  // the schema's default
  EXPECT_TRUE(b[0].constrain_x && b[0].constrain_y);
  EXPECT_EQ(b[1].type, BoundaryType::Traction);
  EXPECT_EQ(b[1].at.side, Side::Right);
  EXPECT_EQ(b[1].layers, 0);  // a traction adds no fictitious layers
  EXPECT_EQ(b[1].traction.x, 1.0e8);
  const SideLayers deepest = deepest_layers(b);
  EXPECT_EQ(deepest.left, 3);
  EXPECT_EQ(deepest.right, 0);
}

TEST(TypedBoundaries, SideNamesRoundTrip) {
  for (Side s : {Side::Left, Side::Right, Side::Bottom, Side::Top}) EXPECT_EQ(side_from_name(side_name(s)), s);
  EXPECT_FALSE(side_from_name("middle"));
  EXPECT_FALSE(boundary_type_from_name("spring"));
  EXPECT_EQ(boundary_type_from_name("velocity"), BoundaryType::Velocity);
}

// The schema refuses these words first; the typed layer refuses them too,
// at their place, instead of making a Fixed boundary of them.
TEST(TypedBoundaries, UnknownTypeAndSideAreInputErrorsAtTheirKeys) {
  const std::string text = "name = \"x\"\ntype = \"spring\"\nside = \"middle\"\n";
  const std::string a = errors_reading(read_boundary_spec, text, "boundary.x");
  EXPECT_CONTAINS(a, position_of(text, "\"spring\"") + ": key 'boundary.x.type': boundary type 'spring' is not one of");
  EXPECT_CONTAINS(a, position_of(text, "\"middle\"") + ": key 'boundary.x.side': 'middle' is not an edge");
}

TEST(TypedBoundaries, NoFailZonesAreTyped) {
  std::string text = tiny_scene();
  text.append(
      "\n[damage]\ntype = \"critical_stretch\"\ncritical_stretch = 0.01\n"
      "[[damage.no_fail]]\nside = \"right\"\nwidth = 2.0e-3\n"
      "[[damage.no_fail]]\nregion = { min = [0.0, 0.0], max = [0.005, 0.01] }\n");
  const Scene scene = scene_from_text(text);
  const auto& z = scene.no_fail_zones();
  ASSERT_EQ(z.size(), 2u);
  EXPECT_EQ(z[0].at.side, Side::Right);
  EXPECT_EQ(z[0].width, 2.0e-3);
  EXPECT_FALSE(z[1].at.side);
  EXPECT_EQ(z[1].at.region.max.x, 0.005);
}

// A depth in horizons marks the points a depth in metres of the same size
// marks (delta = m dx = 3 mm here), follows a change of m, and a named zone
// is reachable from --set.
TEST(TypedBoundaries, NoFailDepthInHorizonsFollowsTheHorizon) {
  const std::string damage = "\n[damage]\ntype = \"critical_stretch\"\ncritical_stretch = 0.01\n";
  const std::string grip =
      tiny_scene() + damage + "[[damage.no_fail]]\nname = \"grip\"\nside = \"right\"\nwidth_horizons = 1.0\n";
  const auto marked = [](const Scene& scene) {
    auto model = Model::build(scene, plugins(), ModelNeeds{true});
    std::size_t n = 0;
    for (auto c : model->points) n += model->no_fail[c] ? 1 : 0;
    return n;
  };
  const Scene metres =
      scene_from_text(tiny_scene() + damage + "[[damage.no_fail]]\nside = \"right\"\nwidth = 3.0e-3\n");
  const Scene horizons = scene_from_text(grip);
  EXPECT_EQ(horizons.no_fail_zones().at(0).depth(3.0e-3), 3.0e-3);
  const std::size_t one = marked(metres);
  EXPECT_EQ(one, 30u);
  EXPECT_EQ(marked(horizons), one);
  // m = 3 -> 4.2 at the same dx: the strip deepens with delta, 3 -> 4.2 mm.
  // The columns sit at x = 0.5 mm + i mm, 10 rows each: 3 columns lie within
  // 3 mm of the right edge (x = 20 mm), 4 within 4.2 mm.
  const Scene wider = scene_from_text(grip, {"lattice.horizon_factor=4.2"});
  EXPECT_EQ(marked(wider), 40u);
  const Scene by_name = scene_from_text(grip, {"damage.no_fail.grip.width_horizons=1.4"});
  EXPECT_EQ(marked(by_name), marked(wider));
}

TEST(TypedBoundaries, NoFailDepthInHorizonsNeedsASideAndNoWidth) {
  const std::string text = "region = { min = [0.0, 0.0], max = [1.0, 1.0] }\nwidth = 1.0e-3\nwidth_horizons = 1.0\n";
  const std::string a = errors_reading(read_no_fail_spec, text, "damage.no_fail.0");
  EXPECT_CONTAINS(a, position_of(text, "1.0\n") + ": key 'damage.no_fail.0.width_horizons': a depth needs a side");
  EXPECT_CONTAINS(a, "key 'damage.no_fail.0.width_horizons': give one of 'width' (m) and 'width_horizons'");
}

TEST(SceneFacts, PluginsSeeOtherSectionsAsTypedFacts) {
  const Scene plain = scene_from_text(tiny_scene());
  EXPECT_FALSE(plain.context().damage_enabled);
  EXPECT_FALSE(plain.context().damage_critical_stretch);
  EXPECT_EQ(plain.context().surface_correction, plain.section("corrections").string("surface"));
  const Scene fixed_s0 =
      scene_from_text(tiny_scene() + "\n[damage]\ntype = \"critical_stretch\"\ncritical_stretch = 0.01\n");
  EXPECT_TRUE(fixed_s0.context().damage_enabled);
  EXPECT_TRUE(fixed_s0.context().damage_critical_stretch);
  const Scene energy = scene_from_text(tiny_scene(), {"corrections.surface=\"energy\""});
  EXPECT_EQ(energy.context().surface_correction, "energy");
}

}  // namespace
}  // namespace pdsim::test
