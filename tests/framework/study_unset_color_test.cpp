// Study files (issue 17, points 1 and 6): `unset = [...]` in a case removes
// scene keys for that case; `color_by` names the key that colours the
// summary plots (default: the first varied key), and must be one the study varies.
#include <gtest/gtest.h>

#include <algorithm>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/scene/overrides.hpp"
#include "pdsim/study/study.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

class StudyUnsetColor : public ::testing::Test {
 protected:
  StudyUnsetColor() : dir_("study-unset-color") { write_text(dir_ / "tiny.toml", tiny_scene()); }
  Study load(const std::string& text) const { return load_study_text(text, (dir_ / "study.toml").string()); }
  std::string error(const std::string& text) const {
    try {
      load(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  ScratchDir dir_;
};

const std::string kHead = "[study]\nscene = \"tiny.toml\"\n";

TEST_F(StudyUnsetColor, ACaseUnsetsKeysOfTheScene) {
  const Study st = load(kHead +
                        "[[case]]\nname = \"by_time\"\nunset = [\"solver.steps\"]\n\"solver.end_time\" = 1e-6\n"
                        "[[case]]\nname = \"by_steps\"\n\"solver.steps\" = 5\n");
  ASSERT_EQ(st.cases.size(), 2u);
  const auto o = st.cases[0].overrides();
  EXPECT_NE(std::find(o.begin(), o.end(), unset_override("solver.steps")), o.end());
  // The unset is no varied key: no results column.
  EXPECT_EQ(std::count(st.keys.begin(), st.keys.end(), "solver.steps"), 1);  // the second case sets it
  // The case's scene really lacks the key, and runs by time.
  const Scene s = scene_from_text(tiny_scene(), o);
  EXPECT_FALSE(s.section("solver").has("steps"));
  EXPECT_TRUE(s.section("solver").has("end_time"));
  const std::string bad = error(kHead + "[[case]]\nunset = [1]\n");
  EXPECT_NE(bad.find("case.unset"), std::string::npos) << bad;
}

TEST_F(StudyUnsetColor, ColorByDefaultsToTheFirstVariedKeyAndMustBeVaried) {
  const std::string sweep =
      "[sweep]\n\"lattice.horizon_factor\" = [3.0, 4.0]\n\"material.youngs_modulus\" = [1e11, 2e11]\n";
  EXPECT_EQ(load(kHead + sweep).color_by, "lattice.horizon_factor");
  EXPECT_EQ(load(kHead + "color_by = \"material.youngs_modulus\"\n" + sweep).color_by, "material.youngs_modulus");
  const std::string text = kHead + "color_by = \"material.type\"\n" + sweep;
  const std::string msg = error(text);
  EXPECT_NE(msg.find("study.color_by"), std::string::npos) << msg;
  EXPECT_NE(msg.find(position_of(text, "\"material.type\"", (dir_ / "study.toml").string())), std::string::npos) << msg;
}

}  // namespace
}  // namespace pdsim::test
