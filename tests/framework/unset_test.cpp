// `--unset KEY` (issue 17, point 1): removes a key, a table or a named
// array entry before the --set overrides apply; a key that is not there is
// an error located at the --unset.
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/scene/overrides.hpp"
#include "pdsim/scene/scene.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

std::vector<std::string> load_errors(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    scene_from_text(text, overrides);
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

TEST(Unset, RemovesAKeyATableAndANamedEntry) {
  const std::string with_nu = edited(tiny_scene(), "density = 7800.0", "density = 7800.0\npoisson_ratio = 0.3");
  // osb_isotropic needs nu; bb_isotropic accepts it: unset a key that the scene has.
  const Scene a = scene_from_text(with_nu, {unset_override("material.poisson_ratio")});
  EXPECT_FALSE(a.section("material").has("poisson_ratio"));
  EXPECT_TRUE(scene_from_text(with_nu).section("material").has("poisson_ratio"));
  // A whole [[boundary]] entry, by its name.
  const Scene b = scene_from_text(tiny_scene(), {unset_override("boundary.pull")});
  ASSERT_EQ(b.root().tables("boundary").size(), 1u);
  EXPECT_EQ(b.root().tables("boundary")[0].string("name"), "clamp");
  // A whole table: [output] falls back to its defaults.
  const Scene c = scene_from_text(tiny_scene(), {unset_override("output")});
  EXPECT_NE(c.section("output").integer("every"), 10);
}

TEST(Unset, AppliesBeforeEverySet) {
  // The set comes first in the list and still wins.
  const Scene s = scene_from_text(tiny_scene(), {"solver.steps=7", unset_override("solver.steps")});
  EXPECT_EQ(s.section("solver").integer("steps"), 7);
  // Unset steps, set end_time: one override switches how a run ends.
  const Scene t = scene_from_text(tiny_scene(), {unset_override("solver.steps"), "solver.end_time=1e-6"});
  EXPECT_FALSE(t.section("solver").has("steps"));
  EXPECT_DOUBLE_EQ(t.section("solver").real("end_time"), 1e-6);
}

TEST(Unset, AKeyThatIsNotThereIsAnErrorAtTheUnset) {
  const auto missing = load_errors(tiny_scene(), {unset_override("material.C11")});
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].rfind("--unset material.C11: ", 0), 0u) << missing[0];
  EXPECT_NE(missing[0].find("no key 'material.C11'"), std::string::npos) << missing[0];
  const auto no_entry = load_errors(tiny_scene(), {unset_override("boundary.push")});
  ASSERT_EQ(no_entry.size(), 1u);
  EXPECT_NE(no_entry[0].find("names: clamp, pull"), std::string::npos) << no_entry[0];
  const auto bad = load_errors(tiny_scene(), {unset_override("material..x")});
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("not a dotted key"), std::string::npos) << bad[0];
}

// The command line: --unset KEY, exit 2 with the location for a key that is not there.
TEST(Unset, CommandLine) {
  ScratchDir dir("unset_cli");
  write_text(dir / "s.toml", tiny_scene());
  const auto ok =
      run_pdsim({"check", (dir / "s.toml").string(), "--unset", "solver.steps", "--set", "solver.end_time=1e-6"});
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("end_time = "), std::string::npos) << ok.output;
  const auto bad = run_pdsim({"check", (dir / "s.toml").string(), "--unset", "material.C11"});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--unset material.C11: the scene has no key 'material.C11'"), std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace pdsim::test
