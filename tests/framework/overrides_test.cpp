// `--set KEY=VALUE` (docs/scenes.md "Program"): any scene key by its dotted path,
// array-of-tables entries by their name, bare words as strings, and errors
// located at the override itself.
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/scene/overrides.hpp"
#include "pdsim/scene/scene.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// The tiny scene with a notch named "notch", so cut-outs can be addressed.
std::string notched_scene() {
  return edited(tiny_scene(), "max = [0.02, 0.01]",
                "max = [0.02, 0.01]\n\n[[body.cutout]]\nname = \"notch\"\nshape = \"square\"\n"
                "center = [0.0, 0.005]\nsize = 2.0e-3\n");
}

std::vector<std::string> override_errors(const std::vector<std::string>& overrides,
                                         const std::string& text = tiny_scene()) {
  try {
    scene_from_text(text, overrides);
  } catch (const InputError& e) {
    return e.messages();
  }
  ADD_FAILURE() << "the overrides were accepted";
  return {};
}

// "--set 'TEXT': " starts the message.
void expect_at_override(const std::string& message, const std::string& text) {
  std::string prefix = "--set '";
  prefix.append(text).append("': ");
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "expected the location " << prefix << " at the start of: " << message;
}

// The one message of a scene loaded with the single override `o`, which
// must be located at that override.
std::string override_error(const std::string& o) {
  const auto errors = override_errors({o});
  EXPECT_EQ(errors.size(), 1u) << o;
  if (errors.empty()) return "";
  expect_at_override(errors[0], o);
  return errors[0];
}

TEST(Overrides, ParsesKeyAndValue) {
  Diagnostics diag;
  Override o;
  ASSERT_TRUE(parse_override(" material.youngs_modulus = 1e9 ", o, diag));
  EXPECT_EQ(o.key, "material.youngs_modulus");
  EXPECT_EQ(o.value, "1e9");
  EXPECT_EQ(o.text, " material.youngs_modulus = 1e9 ");
  // The value may itself hold '=' (only the first one splits).
  ASSERT_TRUE(parse_override("scene.name=a=b", o, diag));
  EXPECT_EQ(o.key, "scene.name");
  EXPECT_EQ(o.value, "a=b");
  EXPECT_FALSE(diag.has_errors());
}

TEST(Overrides, MalformedOverridesAreErrors) {
  for (const std::string bad : {"novalue", "=1", "a..b=1", "material.youngs_modulus=", "a b=1", ".x=1"}) {
    Diagnostics diag;
    Override o;
    EXPECT_FALSE(parse_override(bad, o, diag)) << bad;
    ASSERT_EQ(diag.errors().size(), 1u) << bad;
    EXPECT_TRUE(diag.errors()[0].where.from_override()) << bad;
    expect_at_override(diag.errors()[0].str(), bad);
  }
  Diagnostics diag;
  Override o;
  parse_override("novalue", o, diag);
  EXPECT_CONTAINS(diag.errors()[0].message, "KEY=VALUE");
}

TEST(Overrides, MalformedOverrideFailsTheSceneLoad) {
  EXPECT_CONTAINS(override_error("lattice.horizon_factor"), "KEY=VALUE");
}

TEST(Overrides, SetsAScalar) {
  const Scene s = scene_from_text(tiny_scene(), {"material.youngs_modulus=100e9", "lattice.horizon_factor=4"});
  EXPECT_EQ(s.section("material").real("youngs_modulus"), 100e9);
  EXPECT_EQ(s.section("lattice").real("horizon_factor"), 4.0);
  EXPECT_EQ(s.context().horizon, 4.0e-3);
}

TEST(Overrides, SetsAnArrayInANamedEntry) {
  const Scene s = scene_from_text(tiny_scene(), {"boundary.pull.traction=[1e8,0]"});
  const auto b = s.root().tables("boundary");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1].vec2("traction").x, 1e8);
  EXPECT_EQ(b[1].vec2("traction").y, 0.0);
  // The other entry is untouched.
  EXPECT_EQ(b[0].string("type"), "fixed");
}

TEST(Overrides, SetsAKeyOfANamedCutout) {
  const Scene s = scene_from_text(notched_scene(), {"body.cutout.notch.size=1e-3"});
  EXPECT_EQ(s.section("body").tables("cutout").at(0).real("size"), 1e-3);
}

TEST(Overrides, BareWordsAreStrings) {
  const Scene s =
      scene_from_text(tiny_scene(), {"scene.plane=strain", "scene.name=my run", "material.type=bb_isotropic"});
  EXPECT_EQ(s.section("scene").string("plane"), "strain");
  EXPECT_EQ(s.section("scene").string("name"), "my run");
  EXPECT_EQ(s.context().plane, Plane::Strain);
  // Quoted strings and booleans are TOML.
  const Scene q = scene_from_text(tiny_scene(), {"scene.name=\"quoted\"", "output.frames=false"});
  EXPECT_EQ(q.section("scene").string("name"), "quoted");
  EXPECT_FALSE(q.section("output").boolean("frames"));
}

TEST(Overrides, CreatesAMissingTable) {
  const Scene s = scene_from_text(tiny_scene(), {"damage.type=critical_stretch"});
  ASSERT_TRUE(s.has("damage"));
  EXPECT_EQ(s.section("damage").string("type"), "critical_stretch");
  EXPECT_TRUE(s.context().damage_enabled);
  EXPECT_TRUE(s.section("damage").has("cracked_threshold"));  // and its defaults
}

TEST(Overrides, LaterOverridesWin) {
  const Scene s = scene_from_text(tiny_scene(), {"solver.steps=5", "solver.steps=7"});
  EXPECT_EQ(s.section("solver").integer("steps"), 7);
}

TEST(Overrides, UnknownEntryNameListsTheNames) {
  const std::string msg = override_error("boundary.pul.traction=[1e8,0]");
  EXPECT_CONTAINS(msg, "'pul'");
  EXPECT_CONTAINS(msg, "clamp");
  EXPECT_CONTAINS(msg, "pull");
}

TEST(Overrides, KeyThroughANonTableIsAnError) {
  const std::string msg = override_error("material.youngs_modulus.x=1");
  EXPECT_CONTAINS(msg, "'material.youngs_modulus'");
  EXPECT_CONTAINS(msg, "not a table");
}

TEST(Overrides, WholeEntryCannotBeReplaced) {
  EXPECT_CONTAINS(override_error("boundary.pull=1"), "whole");
}

TEST(Overrides, InvalidTomlValueIsAnError) {
  const std::string msg = override_error("boundary.pull.traction=[1e8,");
  EXPECT_CONTAINS(msg, "not a valid TOML value");
}

TEST(Overrides, ValidationErrorsOfAnOverrideNameTheOverride) {
  // A value of the wrong type and one out of range: both found by the
  // validator, both located at their override rather than at the file.
  const auto errors = override_errors({"lattice.horizon_factor=three", "material.density=-5"});
  ASSERT_EQ(errors.size(), 2u);
  expect_at_override(errors[0], "lattice.horizon_factor=three");
  EXPECT_CONTAINS(errors[0], "expected a real number");
  expect_at_override(errors[1], "material.density=-5");
  EXPECT_CONTAINS(errors[1], "out of range");
}

TEST(Overrides, UnknownKeyOfAnOverrideIsAnErrorAtTheOverride) {
  // docs/scenes.md: an unknown key is an error, as it would be in the file.
  const std::string msg = override_error("material.youngs_modulos=1e9");
  EXPECT_CONTAINS(msg, "unknown key 'material.youngs_modulos'");
  EXPECT_CONTAINS(msg, "did you mean 'youngs_modulus'");
}

// A misspelt section (issue 18, item 9) was blamed on the scene file: the
// table the override creates has no place in the file.
TEST(Overrides, AMisspeltSectionOfAnOverrideIsAnErrorAtTheOverride) {
  const std::string msg = override_error("materail.C11=1e11");
  EXPECT_CONTAINS(msg, "unknown key 'materail'");
  EXPECT_CONTAINS(msg, "did you mean 'material'");
  EXPECT_NOT_CONTAINS(msg, "test.toml");
  const std::string deeper = override_error("output.nosuch.key=1");
  EXPECT_CONTAINS(deeper, "unknown key 'output.nosuch'");
}

TEST(Overrides, FileAndOverrideErrorsAreCollectedTogether) {
  const std::string text = edited(tiny_scene(), "density = 7800.0", "density = -1.0");
  const auto errors = override_errors({"boundary.nosuch.traction=[1,0]"}, text);
  ASSERT_EQ(errors.size(), 2u);
  bool file = false, override = false;
  for (const auto& e : errors) {
    file = file || e.rfind(position_of(text, "-1.0"), 0) == 0;
    override = override || e.rfind("--set 'boundary.nosuch.traction=[1,0]'", 0) == 0;
  }
  EXPECT_TRUE(file);
  EXPECT_TRUE(override);
}

}  // namespace
}  // namespace pdsim::test
