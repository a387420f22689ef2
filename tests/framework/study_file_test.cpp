// Study files (docs/studies.md): strict validation with file:line:column
// and the dotted key, and the expansion into runs (cartesian products,
// linked keys, explicit cases, cases that sweep), against counts and value
// sets worked out by hand from the study text.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/study/study.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

// A study file next to a copy of the tiny scene.
class StudyFile : public ::testing::Test {
 protected:
  StudyFile() : dir_("study-file") { write_text(dir_ / "tiny.toml", tiny_scene()); }
  std::string path() const { return (dir_ / "study.toml").string(); }
  Study load(const std::string& text, const std::vector<std::string>& overrides = {}) const {
    return load_study_text(text, path(), overrides);
  }
  // The messages of the InputError that loading throws (fails the test if none).
  std::vector<std::string> errors(const std::string& text, const std::vector<std::string>& overrides = {}) const {
    try {
      load(text, overrides);
    } catch (const InputError& e) {
      return e.messages();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return {};
  }
  std::string all(const std::vector<std::string>& msgs) const { return join_lines(msgs); }
  static std::string join_lines(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& m : v) s.append(m).append("\n");
    return s;
  }
  std::string at(const std::string& text, const std::string& needle) const { return position_of(text, needle, path()); }

  ScratchDir dir_;
};

const std::string kHead = "[study]\nscene = \"tiny.toml\"\n";

// The value a case gives `key` ("" if none), without the case having to
// be found by the code under test.
std::string setting(const StudyCase& c, const std::string& key) {
  std::string v;
  for (const auto& s : c.settings) {
    if (s.key == key) v = s.value;  // the last one wins, as in apply_overrides
  }
  return v;
}

std::set<std::string> keys_of(const StudyCase& c) {
  std::set<std::string> k;
  for (const auto& s : c.settings) k.insert(s.key);
  return k;
}

TEST_F(StudyFile, BaseSceneAloneIsOneCase) {
  const Study st = load(kHead);
  ASSERT_EQ(st.cases.size(), 1u);
  EXPECT_EQ(st.cases[0].index, 1);
  EXPECT_EQ(st.cases[0].name, "base");
  EXPECT_EQ(st.cases[0].folder, "cases/001_base");
  EXPECT_TRUE(st.cases[0].settings.empty());
  EXPECT_TRUE(st.keys.empty());
  EXPECT_EQ(st.mode, StudyMode::Run);
  EXPECT_EQ(st.name, "study");  // the file's stem
  EXPECT_EQ(st.directory, "out/study");
  EXPECT_EQ(fs::path(st.scene), dir_ / "tiny.toml");  // relative to the study file
  EXPECT_EQ(st.scene_written, "tiny.toml");
}

TEST_F(StudyFile, CartesianProductInFileOrderLastKeyFastest) {
  const std::string text = kHead + R"(name = "m and dx"
mode = "compare"
directory = "out/elsewhere"
[sweep]
"lattice.horizon_factor" = [2, 3, 4]
lattice.spacing = [1.0e-3, 5.0e-4]
)";
  const Study st = load(text);
  EXPECT_EQ(st.name, "m and dx");
  EXPECT_EQ(st.mode, StudyMode::Compare);
  EXPECT_EQ(st.directory, "out/elsewhere");
  ASSERT_EQ(st.cases.size(), 3u * 2u);
  EXPECT_EQ(st.keys, (std::vector<std::string>{"lattice.horizon_factor", "lattice.spacing"}));
  const char* m[] = {"2", "2", "3", "3", "4", "4"};
  // Numbers as the shortest text that reads back to the same double.
  const char* dx[] = {"0.001", "5e-04", "0.001", "5e-04", "0.001", "5e-04"};
  std::set<std::string> folders;
  for (std::size_t i = 0; i < st.cases.size(); ++i) {
    const StudyCase& c = st.cases[i];
    EXPECT_EQ(c.index, static_cast<int>(i) + 1);
    EXPECT_EQ(keys_of(c), (std::set<std::string>{"lattice.horizon_factor", "lattice.spacing"}));
    EXPECT_EQ(setting(c, "lattice.horizon_factor"), m[i]) << i;
    EXPECT_EQ(setting(c, "lattice.spacing"), dx[i]) << i;
    EXPECT_EQ(c.value_of("lattice.spacing"), dx[i]);
    folders.insert(c.folder);
  }
  EXPECT_EQ(folders.size(), 6u);
  EXPECT_EQ(st.cases[0].name, "horizon_factor=2_spacing=0.001");
  EXPECT_EQ(st.cases[5].folder, "cases/006_horizon_factor=4_spacing=5e-04");
  // The overrides are the --set texts the scene loader reads.
  EXPECT_EQ(st.cases[2].overrides(), (std::vector<std::string>{"lattice.horizon_factor=3", "lattice.spacing=0.001"}));
}

TEST_F(StudyFile, ValuesKeepTheirTomlTypes) {
  const Study st = load(kHead + R"([sweep]
"a.real" = [4.0]
"a.word" = ["semi \"circle\""]
"a.pair" = [[1.0e8, 0]]
"a.flag" = [true]
"a.table" = [{ min = [0, 0], "max x" = 1 }]
)");
  ASSERT_EQ(st.cases.size(), 1u);
  const StudyCase& c = st.cases[0];
  EXPECT_EQ(setting(c, "a.real"), "4.0");  // stays a float for the scene's type checks
  EXPECT_EQ(setting(c, "a.word"), "\"semi \\\"circle\\\"\"");
  EXPECT_EQ(setting(c, "a.pair"), "[1e+08, 0]");
  EXPECT_EQ(setting(c, "a.flag"), "true");
  EXPECT_EQ(setting(c, "a.table"), "{ \"max x\" = 1, min = [0, 0] }");
  // Each literal reads back as the same TOML value.
  for (const auto& s : c.settings) {
    const toml::table back = toml::parse("v = " + s.value);
    EXPECT_EQ(toml_literal(*back.get("v")), s.value) << s.key;
  }
}

TEST_F(StudyFile, LinkedKeysAsParallelArraysKeepDeltaFixed) {
  // The paper's m-convergence at fixed delta = m dx = 6e-3.
  const Study st = load(kHead + R"([[zip]]
"lattice.spacing" = [3.0e-3, 2.0e-3, 1.5e-3, 1.0e-3]
"lattice.horizon_factor" = [2, 3, 4, 6]
)");
  ASSERT_EQ(st.cases.size(), 4u);
  for (const auto& c : st.cases) {
    const double dx = std::stod(setting(c, "lattice.spacing"));
    const double m = std::stod(setting(c, "lattice.horizon_factor"));
    EXPECT_NEAR(m * dx, 6.0e-3, 1e-15) << c.name;
  }
  EXPECT_EQ(st.cases[1].name, "spacing=0.002_horizon_factor=3");
  ASSERT_EQ(st.axes.size(), 1u);
  EXPECT_EQ(st.axes[0].keys, (std::vector<std::string>{"lattice.spacing", "lattice.horizon_factor"}));
}

TEST_F(StudyFile, LinkedKeysAsTuplesTimesASweep) {
  const Study st = load(kHead + R"([sweep]
"material.orientation_deg" = [0, 30]

[[zip]]
keys = ["lattice.spacing", "lattice.horizon_factor"]
values = [[2.0e-3, 3], [1.0e-3, 6], [5.0e-4, 12]]
)");
  ASSERT_EQ(st.cases.size(), 2u * 3u);
  std::set<std::pair<std::string, std::string>> pairs;
  for (const auto& c : st.cases) {
    EXPECT_EQ(keys_of(c).size(), 3u);
    pairs.emplace(setting(c, "material.orientation_deg"), setting(c, "lattice.horizon_factor"));
  }
  EXPECT_EQ(pairs.size(), 6u);  // every orientation with every linked pair
  // The sweep comes first in the file, so it is the outer loop.
  EXPECT_EQ(setting(st.cases[0], "material.orientation_deg"), "0");
  EXPECT_EQ(setting(st.cases[2], "material.orientation_deg"), "0");
  EXPECT_EQ(setting(st.cases[3], "material.orientation_deg"), "30");
  EXPECT_EQ(setting(st.cases[2], "lattice.spacing"), "5e-04");
  EXPECT_EQ(setting(st.cases[2], "lattice.horizon_factor"), "12");
}

TEST_F(StudyFile, ExplicitCasesThatAlsoSweep) {
  const Study st = load(kHead + R"([set]
"solver.steps" = 10

[sweep]
"material.youngs_modulus" = [1.0e11, 2.0e11]

[[case]]
name = "coarse"
"lattice.spacing" = 2.0e-3
"lattice.horizon_factor" = 3

[[case]]
name = "fine"
lattice.spacing = 1.0e-3
[case.sweep]
"lattice.horizon_factor" = [2, 3, 4]

[[case]]
"solver.steps" = 5
)");
  // coarse: 1 x 2; fine: 3 x 2; the unnamed one: 1 x 2.
  ASSERT_EQ(st.cases.size(), 2u + 6u + 2u);
  EXPECT_EQ(st.keys, (std::vector<std::string>{"material.youngs_modulus", "lattice.spacing", "lattice.horizon_factor",
                                               "solver.steps"}));
  for (const auto& c : st.cases) {
    // [set] first, so a case's own value wins where it sets the same key.
    ASSERT_FALSE(c.settings.empty());
    EXPECT_EQ(c.settings.front().override_text(), "solver.steps=10");
  }
  EXPECT_EQ(st.cases[0].name, "coarse_youngs_modulus=1e+11");
  EXPECT_EQ(setting(st.cases[0], "lattice.horizon_factor"), "3");
  // fine: the global sweep outside, its own sweep inside.
  EXPECT_EQ(st.cases[2].name, "fine_youngs_modulus=1e+11_horizon_factor=2");
  EXPECT_EQ(setting(st.cases[4], "lattice.horizon_factor"), "4");
  EXPECT_EQ(setting(st.cases[5], "material.youngs_modulus"), "2e+11");
  EXPECT_EQ(setting(st.cases[7], "lattice.horizon_factor"), "4");
  for (int i = 2; i < 8; ++i) EXPECT_EQ(setting(st.cases[i], "lattice.spacing"), "0.001");
  // The unnamed case is named by its values, and overrides [set].
  EXPECT_EQ(st.cases[8].name, "steps=5_youngs_modulus=1e+11");
  EXPECT_EQ(setting(st.cases[8], "solver.steps"), "5");
  EXPECT_EQ(st.cases[8].value_of("solver.steps"), "5");
  EXPECT_EQ(st.cases[0].value_of("solver.steps"), "");  // [set] is not a case's own value
  // Each run knows the [[case]] entry it comes from.
  EXPECT_EQ(st.cases[1].group, "coarse");
  EXPECT_EQ(st.cases[7].group, "fine");
  EXPECT_EQ(st.cases[9].group, "case 3");
}

TEST_F(StudyFile, ShippedStudiesLoadAndEveryCaseSceneIsValid) {
  int studies = 0;
  for (const auto& e : fs::directory_iterator(source_path("share/studies"))) {
    if (e.path().extension() != ".toml") continue;
    ++studies;
    const Study st = load_study(e.path().string());
    EXPECT_GE(st.cases.size(), 2u) << e.path();
    for (const auto& c : st.cases) {
      EXPECT_NO_THROW(load_scene(st.scene, c.overrides(), plugins())) << e.path() << " " << c.name;
    }
  }
  EXPECT_GE(studies, 2);
}

TEST_F(StudyFile, CommandLineSetsAreFixedForEveryCase) {
  const Study st =
      load(kHead + "[sweep]\n\"lattice.horizon_factor\" = [2, 3]\n", {"solver.steps=7", "material.type=bb_isotropic"});
  ASSERT_EQ(st.cases.size(), 2u);
  for (const auto& c : st.cases) {
    EXPECT_EQ(setting(c, "solver.steps"), "7");
    EXPECT_EQ(setting(c, "material.type"), "bb_isotropic");
  }
  ASSERT_EQ(st.fixed.size(), 2u);
  EXPECT_TRUE(st.fixed[0].where.from_override());
  EXPECT_EQ(st.keys, (std::vector<std::string>{"lattice.horizon_factor"}));
}

TEST_F(StudyFile, UnknownKeysNameTheirPlaceAndASuggestion) {
  const std::string text = kHead + "descripton = \"typo\"\n[sweeps]\n\"lattice.spacing\" = [1.0e-3]\n";
  const auto msgs = errors(text);
  ASSERT_EQ(msgs.size(), 2u) << all(msgs);  // every problem at once
  EXPECT_CONTAINS(all(msgs), at(text, "descripton") + ": unknown key 'study.descripton' (did you mean 'description'?)");
  EXPECT_CONTAINS(all(msgs), at(text, "sweeps") + ": unknown key 'sweeps' (did you mean 'sweep'?)");
}

TEST_F(StudyFile, PlotAndSheetKeysAreChecked) {
  const std::string text = kHead + R"([sweep]
"lattice.horizon_factor" = [2, 3]
[[plot]]
x = "lattice.horizon_factor"
y = "points"
colour = "red"
[[plot]]
x = "lattice.horizon_factr"
y = "field_rel_l2"
[sheet]
rows = "lattice.horizon_factor"
)";
  const auto msgs = errors(text);
  const std::string a = all(msgs);
  EXPECT_CONTAINS(a, at(text, "colour") + ": unknown key 'plot.colour'");
  EXPECT_CONTAINS(a, "'lattice.horizon_factr' is not a column of the results (did you mean 'lattice.horizon_factor'?)");
  EXPECT_CONTAINS(a, "'field_rel_l2' is known only to a comparison");
  EXPECT_CONTAINS(a, "give both 'rows' and 'columns'");
}

TEST_F(StudyFile, WrongTypesAndValues) {
  const std::string text = kHead + R"(mode = "sweep"
[sweep]
"lattice.spacing" = 1.0e-3
"lattice.horizon_factor" = []
[[zip]]
"a.b" = [1, 2, 3]
"a.c" = [1, 2]
[[zip]]
keys = ["a.d", "a.e"]
values = [[1, 2], [3]]
)";
  const std::string a = all(errors(text));
  EXPECT_CONTAINS(a, at(text, "\"sweep\"") + ": key 'study.mode': 'sweep' is not a mode (one of: run, compare)");
  EXPECT_CONTAINS(
      a, at(text, "\"lattice.spacing\"") +
             ": key 'sweep.lattice.spacing': expected a non-empty array of the values to sweep, not a real number");
  EXPECT_CONTAINS(a, at(text, "\"lattice.horizon_factor\"") + ": key 'sweep.lattice.horizon_factor'");
  EXPECT_CONTAINS(a,
                  at(text, "\"a.c\"") +
                      ": [[zip]] entry 1: linked keys need the same number of values, but 'a.c' has 2 and 'a.b' has 3");
  EXPECT_CONTAINS(a, at(text, "[3]") + ": key 'zip.values': expected a tuple of 2 values");
}

// The study's own keys are checked by the scene validator against the
// study schema: the scene's wording for types, ranges and missing keys.
TEST_F(StudyFile, StudyKeysAreCheckedByTheSceneValidator) {
  const std::string text = kHead + "repeat = 101\nname = 7\n[[plot]]\ny = \"points\"\nlog_x = \"yes\"\n";
  const std::string a = all(errors(text));
  EXPECT_CONTAINS(a, at(text, "101") + ": key 'study.repeat': value 101");
  EXPECT_CONTAINS(a, "is out of range (allowed: [1");
  EXPECT_CONTAINS(a, at(text, "7") + ": key 'study.name': expected a string, got integer 7");
  EXPECT_CONTAINS(a, at(text, "[[plot]]") + ": missing required key 'plot.x' (the column on the x axis)");
  EXPECT_CONTAINS(a, at(text, "\"yes\"") + ": key 'plot.log_x': expected true or false");
}

TEST_F(StudyFile, MissingAndBadScene) {
  EXPECT_CONTAINS(all(errors("[study]\nname = \"x\"\n")), "key 'study.scene' is required");
  EXPECT_CONTAINS(all(errors("[sweep]\n\"a.b\" = [1]\n")), "no [study] table");
  const std::string text = "[study]\nscene = \"nosuch.toml\"\n";
  const std::string a = all(errors(text));
  EXPECT_CONTAINS(a, at(text, "\"nosuch.toml\"") + ": key 'study.scene': no scene file");
  EXPECT_CONTAINS(a, "nosuch.toml");
}

TEST_F(StudyFile, AKeyVariedTwiceIsAnError) {
  const std::string text = kHead + R"([set]
"lattice.spacing" = 1.0e-3
[sweep]
"lattice.spacing" = [1.0e-3, 2.0e-3]
"lattice.horizon_factor" = [2, 3]
[[zip]]
"lattice.horizon_factor" = [4, 5]
"solver.steps" = [1, 2]
[[case]]
"solver.steps" = 3
)";
  const std::string a = all(errors(text));
  EXPECT_CONTAINS(a, "key 'lattice.horizon_factor' is swept twice");
  EXPECT_CONTAINS(a, "key 'solver.steps' is set by this case but swept for every case");
  EXPECT_CONTAINS(a, "key 'set.lattice.spacing' is also swept");
  // --set may fix only what the study leaves alone.
  const std::string b = all(errors(kHead + "[sweep]\n\"lattice.spacing\" = [1.0e-3]\n", {"lattice.spacing=2e-3"}));
  EXPECT_CONTAINS(b, "--set 'lattice.spacing=2e-3': 'lattice.spacing' is varied by the study");
}

TEST_F(StudyFile, CaseNamesAndDottedKeysAreChecked) {
  const std::string text = kHead + R"([[case]]
name = "a"
"lattice..spacing" = 1
[[case]]
name = "a"
)";
  const std::string a = all(errors(text));
  EXPECT_CONTAINS(a, "'lattice..spacing' is not a dotted scene key");
  EXPECT_CONTAINS(a, "two cases are named 'a'");
}

TEST_F(StudyFile, SheetCellsMustTellTheCasesApart) {
  const std::string text = kHead + R"([sweep]
"lattice.spacing" = [1.0e-3, 2.0e-3]
"lattice.horizon_factor" = [2, 3]
"solver.steps" = [1, 2]
[sheet]
rows = "lattice.spacing"
columns = "lattice.horizon_factor"
)";
  EXPECT_CONTAINS(all(errors(text)), "fall in the same cell");
  // Two keys that tell the cases apart lay out a 2 x 2 sheet.
  const std::string ok = kHead + R"([sweep]
"lattice.spacing" = [1.0e-3, 2.0e-3]
"lattice.horizon_factor" = [2, 3]
[sheet]
rows = "lattice.spacing"
columns = "lattice.horizon_factor"
)";
  const Study st = load(ok);
  EXPECT_TRUE(st.sheet.requested);
  EXPECT_EQ(st.sheet.image, "damage.png");
  EXPECT_EQ(st.sheet.columns, "lattice.horizon_factor");
}

TEST_F(StudyFile, SyntaxErrorHasItsLine) {
  const std::string text = kHead + "[sweep\n";
  const auto msgs = errors(text);
  ASSERT_FALSE(msgs.empty());
  EXPECT_CONTAINS(msgs.front(), path() + ":3:");
  EXPECT_CONTAINS(msgs.front(), "TOML syntax error");
}

TEST_F(StudyFile, TooManyCasesIsRefused) {
  std::string a = "[", b = "[";
  for (int i = 0; i < 101; ++i) a.append(i ? ", " : "").append(std::to_string(i));
  for (int i = 0; i < 100; ++i) b.append(i ? ", " : "").append(std::to_string(i));
  const std::string text = kHead + "[sweep]\n\"x.a\" = " + a + "]\n\"x.b\" = " + b + "]\n";
  EXPECT_CONTAINS(all(errors(text)), "expands to 10100 runs");
  // 100 x 100 is allowed.
  const std::string fits = kHead + "[sweep]\n\"x.a\" = " + b + "]\n\"x.b\" = " + b + "]\n";
  EXPECT_EQ(load(fits).cases.size(), 10000u);
}

TEST_F(StudyFile, LoadsFromAFile) {
  write_text(dir_ / "study.toml", kHead + "[sweep]\n\"lattice.horizon_factor\" = [2, 3]\n");
  const Study st = load_study(path());
  EXPECT_EQ(st.cases.size(), 2u);
  EXPECT_CONTAINS(st.text, "[sweep]");
  try {
    load_study((dir_ / "nosuch.toml").string());
    ADD_FAILURE() << "no error for a missing study file";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "cannot open the study file");
  }
}

}  // namespace
}  // namespace pdsim::test
