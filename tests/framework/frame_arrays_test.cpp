// The point arrays of a frame (docs/scenes.md "Frames"): the ones asked for
// are written, and one the scene cannot use is left out rather than written
// as a column of constants that looks meaningful.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "framework/test_helpers.hpp"
#include "pdsim/run/output_writer.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

const std::string kAllFields =
    "fields = [\"displacement\", \"velocity\", \"damage\", \"grain\", \"orientation_deg\", \"force\", "
    "\"dilatation\", \"point_kind\"]";

std::vector<std::string> array_names(const std::string& scene, bool dynamics) {
  const auto model = model_from_text(scene, dynamics);
  const Scene parsed = scene_from_text(scene);
  const OutputWriter writer("unused", "frame", parsed.section("output"));
  std::vector<std::string> names;
  for (const auto& a : writer.frame_cloud(*model).arrays) names.push_back(a.name);
  return names;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The tiny scene asking for every array, with the material block replaced.
std::string scene_with(const std::string& material) {
  std::string text = edited(tiny_scene(), "every = 10\n", "every = 10\n" + kAllFields + "\n");
  return edited(text,
                "type = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\nfracture_toughness = 50.0e6\n",
                material);
}

TEST(FrameArrays, IsotropicMaterialWritesNoOrientation) {
  const auto names =
      array_names(scene_with("type = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\n"), true);
  EXPECT_FALSE(has(names, "orientation_deg"));
  // No [damage]: no damage array; one grain: no grain array; bond-based: no dilatation.
  EXPECT_FALSE(has(names, "damage"));
  EXPECT_FALSE(has(names, "grain"));
  EXPECT_FALSE(has(names, "dilatation"));
  for (const char* kept : {"displacement", "velocity", "force", "point_kind"}) EXPECT_TRUE(has(names, kept)) << kept;
}

TEST(FrameArrays, CubicCrystalWritesItsOrientation) {
  const std::string cubic =
      "type = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\n"
      "orientation_deg = 30.0\n";
  const auto names = array_names(scene_with(cubic), true);
  EXPECT_TRUE(has(names, "orientation_deg"));
  EXPECT_TRUE(has(names, "dilatation"));  // state-based
}

// Each array carries its unit and meaning (written as the frame's "units"
// field data): force is a density, point_kind lists its codes.
TEST(FrameArrays, ArraysCarryTheirUnits) {
  const std::string text = scene_with("type = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\n");
  const auto model = model_from_text(text, true);
  const OutputWriter writer("unused", "frame", scene_from_text(text).section("output"));
  std::map<std::string, std::string> unit, meaning;
  for (const auto& a : writer.frame_cloud(*model).arrays) {
    unit[a.name] = a.unit;
    meaning[a.name] = a.meaning;
  }
  EXPECT_EQ(unit["displacement"], "m");
  EXPECT_EQ(unit["velocity"], "m/s");
  EXPECT_EQ(unit["force"], "N/m^3");
  EXPECT_CONTAINS(meaning["force"], "force per unit volume");
  EXPECT_CONTAINS(meaning["point_kind"], "1 material point, 2 fictitious boundary point");
}

TEST(FrameArrays, StaticsWritesNoVelocity) {
  const std::string statics =
      edited(scene_with("type = \"bb_isotropic\"\nyoungs_modulus = 200.0e9\ndensity = 7800.0\n"),
             "type = \"velocity_verlet\"\nsteps = 20\n", "type = \"cg_static\"\n");
  const auto names = array_names(statics, false);
  EXPECT_FALSE(has(names, "velocity"));
  EXPECT_TRUE(has(names, "displacement"));
}

}  // namespace
}  // namespace pdsim::test
