// Strict scenes (docs/scenes.md "Errors"): every kind of problem is an
// error with file:line:column and the dotted key, all of them are collected,
// defaults are filled in, and the resolved scene reads back to itself.
// Expected positions are counted from the scene text, not taken from the
// validator.
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// The messages of loading `text` ({} and a test failure if it loads).
std::vector<std::string> errors_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    scene_from_text(text, overrides);
  } catch (const InputError& e) {
    return e.messages();
  }
  ADD_FAILURE() << "the scene was accepted:\n" << text;
  return {};
}

// The one message of a scene with exactly one problem.
std::string single_error(const std::string& text) {
  const auto errors = errors_of(text);
  EXPECT_EQ(errors.size(), 1u);
  std::string all;
  for (const auto& e : errors) all.append(e).append("\n");
  return errors.size() == 1 ? errors.front() : all;
}

// The message starts with "file:line:column: ".
void expect_located(const std::string& message, const std::string& position) {
  std::string prefix = position;
  prefix.append(": ");
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "expected the position " << position << " at the start of: " << message;
}

TEST(SceneValidation, TheTinySceneIsValid) {
  const Scene s = scene_from_text(tiny_scene());
  EXPECT_EQ(s.section("material").string("type"), "bb_isotropic");
  EXPECT_EQ(s.context().horizon, 3.0 * 1.0e-3);
  EXPECT_FALSE(s.context().damage_enabled);
}

TEST(SceneValidation, UnknownKeySuggestsTheNearestAndGivesItsPosition) {
  const std::string text = edited(tiny_scene(), "density = 7800.0", "densty = 7800.0\ndensity = 7800.0");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "densty"));
  EXPECT_CONTAINS(msg, "unknown key 'material.densty'");
  EXPECT_CONTAINS(msg, "did you mean 'density'");
}

TEST(SceneValidation, UnknownKeyInAnArrayOfTablesNamesTheEntry) {
  const std::string text = edited(tiny_scene(), "side = \"right\"", "side = \"right\"\ntractoin = [1.0, 0.0]");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "tractoin"));
  EXPECT_CONTAINS(msg, "'boundary.pull.tractoin'");
  EXPECT_CONTAINS(msg, "did you mean 'traction'");
}

TEST(SceneValidation, WrongTypeGivesTheValuePositionAndBothTypes) {
  const std::string text = edited(tiny_scene(), "horizon_factor = 3.0", "horizon_factor = \"three\"");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "\"three\""));
  EXPECT_CONTAINS(msg, "'lattice.horizon_factor'");
  EXPECT_CONTAINS(msg, "expected a real number");
  EXPECT_CONTAINS(msg, "string \"three\"");
}

TEST(SceneValidation, WrongTypeInsideAnArrayPointsAtTheEntry) {
  const std::string text = edited(tiny_scene(), "max = [0.02, 0.01]", "max = [0.02, \"top\"]");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "\"top\""));
  EXPECT_CONTAINS(msg, "'body.max'");
}

TEST(SceneValidation, OutOfRangeGivesTheValueAndTheAllowedRange) {
  const std::string text = edited(tiny_scene(), "horizon_factor = 3.0", "horizon_factor = 0.5");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "0.5"));
  EXPECT_CONTAINS(msg, "'lattice.horizon_factor'");
  EXPECT_CONTAINS(msg, "out of range");
  EXPECT_CONTAINS(msg, "0.5");
}

TEST(SceneValidation, NonPositiveModulusIsOutOfRange) {
  const std::string text = edited(tiny_scene(), "youngs_modulus = 200.0e9", "youngs_modulus = -1.0");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "-1.0"));
  EXPECT_CONTAINS(msg, "'material.youngs_modulus'");
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(SceneValidation, MissingRequiredKeyPointsAtItsTable) {
  const std::string text = edited(tiny_scene(), "thickness = 1.0e-3\n", "");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "[scene]"));
  EXPECT_CONTAINS(msg, "missing required key 'scene.thickness'");
}

TEST(SceneValidation, MissingRequiredSectionIsReported) {
  const std::string text = edited(tiny_scene(), "[solver]\ntype = \"velocity_verlet\"\nsteps = 20\n", "");
  const std::string msg = single_error(text);
  EXPECT_CONTAINS(msg, "missing required key 'solver'");
  EXPECT_EQ(msg.rfind("test.toml", 0), 0u) << msg;
}

TEST(SceneValidation, UnknownPluginTypeListsTheRegisteredOnes) {
  const std::string text = edited(tiny_scene(), "type = \"bb_isotropic\"", "type = \"bb_isotropc\"");
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u) << "the keys of an unknown type cannot be judged, so no further errors";
  const std::string& msg = errors.front();
  expect_located(msg, position_of(text, "\"bb_isotropc\""));
  EXPECT_CONTAINS(msg, "'material.type'");
  EXPECT_CONTAINS(msg, "unknown material 'bb_isotropc'");
  EXPECT_CONTAINS(msg, "did you mean 'bb_isotropic'");
  for (const char* name : {"bb_cubic", "bb_isotropic", "osb_cubic", "osb_isotropic"}) EXPECT_CONTAINS(msg, name);
  EXPECT_NOT_CONTAINS(msg, "velocity_verlet");
}

TEST(SceneValidation, UnknownSolverTypeListsIntegrators) {
  const std::string text = edited(tiny_scene(), "type = \"velocity_verlet\"", "type = \"leapfrog\"");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "\"leapfrog\""));
  EXPECT_CONTAINS(msg, "unknown integrator 'leapfrog'");
  EXPECT_CONTAINS(msg, "velocity_verlet");
  EXPECT_CONTAINS(msg, "adr");
}

TEST(SceneValidation, UnknownBoundaryTypeListsTheVariants) {
  const std::string text = edited(tiny_scene(), "type = \"fixed\"", "type = \"fixd\"");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "\"fixd\""));
  EXPECT_CONTAINS(msg, "'boundary.clamp.type'");
  EXPECT_CONTAINS(msg, "'fixd'");
  EXPECT_CONTAINS(msg, "did you mean 'fixed'");
  for (const char* name : {"fixed", "traction", "velocity"}) EXPECT_CONTAINS(msg, name);
}

TEST(SceneValidation, UnknownShapeListsTheShapes) {
  const std::string text = edited(tiny_scene(), "shape = \"rectangle\"", "shape = \"rectangel\"");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "\"rectangel\""));
  EXPECT_CONTAINS(msg, "'body.shape'");
  EXPECT_CONTAINS(msg, "did you mean 'rectangle'");
  for (const char* name : {"circle", "polygon", "rectangle", "semicircle", "square", "triangle"}) {
    EXPECT_CONTAINS(msg, name);
  }
}

TEST(SceneValidation, KeyOfAnotherShapeIsUnknown) {
  // `size` belongs to the notch shapes, not to a rectangle.
  const std::string text = edited(tiny_scene(), "max = [0.02, 0.01]", "max = [0.02, 0.01]\nsize = 1.0e-3");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "size"));
  EXPECT_CONTAINS(msg, "unknown key 'body.size'");
}

TEST(SceneValidation, DuplicateEntryNamesAreAnError) {
  const std::string text = edited(tiny_scene(), "name = \"pull\"", "name = \"clamp\"");
  const auto errors = errors_of(text);
  ASSERT_FALSE(errors.empty());
  bool found = false;
  for (const auto& e : errors) found = found || e.find("named 'clamp'") != std::string::npos;
  EXPECT_TRUE(found) << errors.front();
}

TEST(SceneValidation, CollectsEveryError) {
  std::string text = edited(tiny_scene(), "horizon_factor = 3.0", "horizon_factor = 100.0");  // range
  text = edited(text, "density = 7800.0", "density = \"heavy\"");                             // type
  text = edited(text, "steps = 20", "stesp = 20\nsteps = 20");                                // unknown key
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 3u);
  // In the order of the sections, each at its own place.
  expect_located(errors[0], position_of(text, "100.0"));
  expect_located(errors[1], position_of(text, "\"heavy\""));
  expect_located(errors[2], position_of(text, "stesp"));
  EXPECT_CONTAINS(errors[0], "lattice.horizon_factor");
  EXPECT_CONTAINS(errors[1], "material.density");
  EXPECT_CONTAINS(errors[2], "solver.stesp");
}

TEST(SceneValidation, TomlSyntaxErrorGivesTheLine) {
  const std::string text = edited(tiny_scene(), "density = 7800.0", "density = = 7800.0");
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u);
  std::string line = "test.toml:";
  line.append(std::to_string(text_position(text, "density = =").line)).append(":");
  EXPECT_EQ(errors.front().rfind(line, 0), 0u) << errors.front();
  EXPECT_CONTAINS(errors.front(), "TOML syntax error");
}

TEST(SceneValidation, PluginCrossKeyChecksRun) {
  // An isotropic model takes the material once: E, or a cubic crystal, not both.
  const std::string text =
      edited(tiny_scene(), "density = 7800.0", "density = 7800.0\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9");
  const std::string msg = single_error(text);
  expect_located(msg, position_of(text, "200.0e9"));
  EXPECT_CONTAINS(msg, "material.youngs_modulus");
  EXPECT_CONTAINS(msg, "not both");
}

// The real plugins plus tests/plugins/good, whose test_one_grain check fails
// on request.
const Registry& plugins_and_good() {
  static const std::unique_ptr<Registry> r = [] {
    auto reg = std::make_unique<Registry>();
    reg->load_directory(PDSIM_PLUGIN_DIR);
    reg->load_library(test_plugin_library("good"));
    return reg;
  }();
  return *r;
}

std::vector<std::string> errors_with_good(const std::string& text) {
  try {
    load_scene_text(text, "test.toml", {}, plugins_and_good());
  } catch (const InputError& e) {
    return e.messages();
  }
  ADD_FAILURE() << "the scene was accepted:\n" << text;
  return {};
}

TEST(SceneValidation, PluginCheckThatFailsIsLocatedAtItsKey) {
  std::string text = tiny_scene();
  text.append("\n[microstructure]\ntype = \"test_one_grain\"\norientation_deg = 120.0\n");
  const auto errors = errors_with_good(text);
  ASSERT_EQ(errors.size(), 1u);
  expect_located(errors[0], position_of(text, "120.0"));
  EXPECT_CONTAINS(errors[0], "microstructure.orientation_deg");
  EXPECT_CONTAINS(errors[0], "test check");
}

TEST(SceneValidation, PluginCheckThatCrashesNamesPluginAndLibrary) {
  std::string text = tiny_scene();
  text.append("\n[microstructure]\ntype = \"test_one_grain\"\norientation_deg = -120.0\n");
  const auto errors = errors_with_good(text);
  ASSERT_EQ(errors.size(), 1u);
  expect_located(errors[0], position_of(text, "[microstructure]"));
  EXPECT_CONTAINS(errors[0], "'test_one_grain'");
  EXPECT_CONTAINS(errors[0], "libpdsim_test_good.so");
  EXPECT_CONTAINS(errors[0], "the test check crashed");
}

TEST(SceneValidation, DefaultsAreFilledIn) {
  const Scene s = scene_from_text(tiny_scene());
  // docs/scenes.md: corrections default to the moment-matching and
  // partial-volume schemes.
  EXPECT_EQ(s.section("corrections").string("surface"), "moment");
  EXPECT_EQ(s.section("corrections").string("volume"), "partial_volume");
  EXPECT_EQ(s.section("scene").string("plane"), "stress");
  EXPECT_EQ(s.section("output").string("directory"), "out");
  EXPECT_EQ(s.section("output").integer("every"), 10);  // given
  EXPECT_TRUE(s.section("output").has("fields"));
  EXPECT_TRUE(s.section("lattice").has("kernel"));
  // Defaults inside an array-of-tables entry and inside a plugin's section.
  const auto boundaries = s.root().tables("boundary");
  ASSERT_EQ(boundaries.size(), 2u);
  EXPECT_EQ(boundaries[0].path(), "boundary.clamp");
  EXPECT_EQ(boundaries[0].integer("layers"), 3);  // docs/scenes.md: three fictitious layers
  EXPECT_EQ(boundaries[0].strings("components"), (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(boundaries[1].has("ramp_time"));
  EXPECT_TRUE(s.section("solver").has("safety_factor"));
  EXPECT_FALSE(s.section("solver").has("dt"));  // optional without a default stays unset
  EXPECT_FALSE(s.has("damage"));                // absent optional sections stay absent
}

TEST(SceneValidation, ResolvedTextReadsBackToTheSameScene) {
  std::string text = edited(tiny_scene(), "max = [0.02, 0.01]",
                            "max = [0.02, 0.01]\n\n[[body.cutout]]\nname = \"notch\"\nshape = \"square\"\n"
                            "center = [0.0, 0.005]\nsize = 2.0e-3\n");
  text.append(
      "\n[damage]\ntype = \"critical_stretch\"\n\n[[output.probe]]\nname = \"mid\"\n"
      "from = [0.0, 0.005]\nto = [0.02, 0.005]\npoints = 11\n");
  const Scene first = scene_from_text(text);
  const std::string resolved = first.resolved_text();
  const Scene second = load_scene_text(resolved, "test.toml", {}, plugins());
  EXPECT_EQ(second.resolved(), first.resolved());
  EXPECT_EQ(second.resolved_text(), resolved);
  // The resolved text carries what the original left to defaults.
  EXPECT_CONTAINS(resolved, "partial_volume");
  EXPECT_CONTAINS(resolved, "cracked_threshold");
  EXPECT_EQ(second.section("body").tables("cutout").at(0).real("size"), 2.0e-3);
  EXPECT_EQ(second.section("output").tables("probe").at(0).integer("points"), 11);
}

}  // namespace
}  // namespace pdsim::test
