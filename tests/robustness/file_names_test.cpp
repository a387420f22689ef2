// Names that become file names (issue 18, item 2): a probe named
// "../../evil_probe" wrote outside --out, "/abs/name" wrote to that absolute
// path, "" wrote probes/.csv.  Every such name (probes, boundaries,
// cut-outs; a study's cases, plots and sheet image) is one plain path
// segment, or the input is refused with exit 2 at file:line:column.
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/study/study.hpp"
#include "pdsim/util/file_name.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

const char* const kBadNames[] = {"../../evil_probe", "/abs/name", "",     "..",         ".hidden", "a/b",
                                 "a\\\\b",           "-rf",       "x..y", "tab\\there", "sp ace"};

TEST(FileNames, TheRuleAcceptsPlainNamesAndRefusesPathsAndOddCharacters) {
  for (const char* ok : {"pull", "TRIG1.5", "m_gbc0.5", "centre_y0", "a-b+c=d", "A"}) {
    EXPECT_EQ(file_name_problem(ok), "") << ok;
  }
  EXPECT_CONTAINS(file_name_problem(""), "empty");
  EXPECT_CONTAINS(file_name_problem("../x"), "'/'");
  EXPECT_CONTAINS(file_name_problem("/abs/name"), "'/'");
  EXPECT_CONTAINS(file_name_problem("a\\b"), "'\\'");
  EXPECT_CONTAINS(file_name_problem(".."), "'..'");
  EXPECT_CONTAINS(file_name_problem("x..y"), "'..'");
  EXPECT_CONTAINS(file_name_problem(".hidden"), "starts with '.'");
  EXPECT_CONTAINS(file_name_problem("-rf"), "starts with '-'");
  EXPECT_CONTAINS(file_name_problem("sp ace"), "a space");
  EXPECT_CONTAINS(file_name_problem(std::string("nul\0", 4)), "0x00");
  EXPECT_CONTAINS(file_name_problem(std::string(kMaxFileNameLength + 1, 'x')), "characters long");
  EXPECT_EQ(file_name_problem(std::string(kMaxFileNameLength, 'x')), "");
}

std::string with_probe(const std::string& name) {
  return tiny_scene() + "\n[[output.probe]]\nname = \"" + name + "\"\nfrom = [0.0, 0.005]\nto = [0.02, 0.005]\n";
}

std::string refusal(const std::string& text) {
  return input_error_of([&] { scene_from_text(text); });
}

TEST(FileNames, PathLikeProbeNamesAreRefusedAtTheirPosition) {
  for (const char* bad : kBadNames) {
    SCOPED_TRACE(bad);
    const std::string text = with_probe(bad);
    const std::string msg = refusal(text);
    std::string needle = "\"";
    needle.append(bad).append("\"\nfrom");
    EXPECT_CONTAINS(msg, position_of(text, needle, "test.toml"));
    EXPECT_CONTAINS(msg, "key 'output.probe.name'");
    EXPECT_CONTAINS(msg, "a file name");
  }
  EXPECT_NO_THROW(scene_from_text(with_probe("mid_line")));
}

TEST(FileNames, BoundaryAndCutoutNamesAreFileNamesToo) {
  const std::string boundary = edited(tiny_scene(), "name = \"pull\"", "name = \"../pull\"");
  EXPECT_CONTAINS(refusal(boundary), position_of(boundary, "\"../pull\"") + ": key 'boundary.name'");
  const std::string cutout = tiny_scene() +
                             "\n[[body.cutout]]\nname = \"/tmp/hole\"\nshape = \"circle\"\ncenter = [0.01, 0.005]\n"
                             "size = 0.002\n";
  EXPECT_CONTAINS(refusal(cutout), position_of(cutout, "\"/tmp/hole\"") + ": key 'body.cutout.name'");
}

// Through the program: exit 2 with the position, and nothing written, in
// --out or outside it.
TEST(FileNames, ProgramRefusesAnEscapingProbeWithExitTwoAndWritesNothing) {
  ScratchDir dir("file-names-cli");
  const fs::path scene = dir / "scene.toml", out = dir / "a" / "b" / "out";
  const std::string text = with_probe("../../evil_probe");
  write_text(scene, text);
  for (const char* command : {"check", "run"}) {
    SCOPED_TRACE(command);
    const CommandResult r = run_pdsim({command, scene.string(), "--out", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_CONTAINS(r.output, position_of(text, "\"../../evil_probe\"", scene.string()));
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "a" / "evil_probe.csv"));
  EXPECT_FALSE(fs::exists(dir / "a" / "b" / "evil_probe.csv"));
}

class StudyNames : public ::testing::Test {
 protected:
  StudyNames() : dir_("file-names-study") { write_text(dir_ / "tiny.toml", tiny_scene()); }
  std::string refused(const std::string& text) const {
    return input_error_of([&] { load_study_text(text, (dir_ / "study.toml").string(), {}); });
  }
  std::string at(const std::string& text, const std::string& needle) const {
    return position_of(text, needle, (dir_ / "study.toml").string());
  }
  ScratchDir dir_;
};

TEST_F(StudyNames, CasePlotAndSheetNamesThatArePathsAreRefused) {
  const std::string head = "[study]\nscene = \"tiny.toml\"\n";
  const std::string c = head + "[[case]]\nname = \"../../escape\"\n\"solver.steps\" = 10\n";
  EXPECT_CONTAINS(refused(c), at(c, "\"../../escape\"") + ": key 'case.name'");
  const std::string p = head +
                        "[[case]]\nname = \"a\"\n\"solver.steps\" = 10\n[[plot]]\nname = \"/tmp/plot\"\n"
                        "x = \"points\"\ny = \"wall_seconds\"\n";
  EXPECT_CONTAINS(refused(p), at(p, "\"/tmp/plot\"") + ": key 'plot.name'");
  const std::string s = head + "[sheet]\nimage = \"../../../etc/passwd\"\n";
  EXPECT_CONTAINS(refused(s), at(s, "\"../../../etc/passwd\"") + ": key 'sheet.image'");
  const std::string e = head + "[[case]]\nname = \"\"\n\"solver.steps\" = 10\n";
  EXPECT_CONTAINS(refused(e), "is empty");
}

}  // namespace
}  // namespace pdsim::test
