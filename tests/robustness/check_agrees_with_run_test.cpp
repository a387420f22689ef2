// `pdsim check` agrees with `pdsim run` (issue 18, item 7): a cut-out
// covering the whole body, a boundary region between lattice points and
// lattice.spacing = 1 were accepted by check (exit 0) and refused by run
// (exit 2).  Both now refuse them, with the same message, and the message
// says what is wrong (item 8: cut-outs that remove every point say so).
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

struct Case {
  const char* what;
  std::string text;
  std::string needle;   // where the message points
  std::string message;  // what it says
};

std::vector<Case> cases() {
  const std::string& t = tiny_scene();
  return {
      {"a cut-out covering the body",
       t + "\n[[body.cutout]]\nname = \"all\"\nshape = \"rectangle\"\nmin = [-0.01, -0.01]\nmax = [0.03, 0.02]\n",
       "[[body.cutout]]", "the cut-outs remove every lattice point of the body"},
      {"a boundary region between lattice points",
       t + "\n[[boundary]]\nname = \"dot\"\ntype = \"fixed\"\nregion = { min = [0.0101, 0.0041], max = [0.0104, "
           "0.0044] }\n",
       "{ min = [0.0101", "boundary 'dot' selects no points"},
      {"a spacing larger than the body", edited(t, "spacing = 1.0e-3", "spacing = 1"), "1\nhorizon_factor",
       "the body holds no lattice point"},
      {"a no-fail region between lattice points",
       t + "\n[damage]\ntype = \"critical_stretch\"\n[[damage.no_fail]]\n"
           "region = { min = [0.0101, 0.0041], max = [0.0104, 0.0044] }\n",
       "{ min = [0.0101", "this no-fail region holds no points"},
  };
}

TEST(CheckAgreesWithRun, WhatRunRefusesCheckRefusesWithTheSameMessage) {
  ScratchDir dir("check-agrees");
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.what);
    const fs::path scene = dir / "scene.toml";
    write_text(scene, c.text);
    const CommandResult check = run_pdsim({"check", scene.string()});
    EXPECT_EQ(check.exit_code, 2) << check.output;
    EXPECT_CONTAINS(check.output, c.message);
    EXPECT_CONTAINS(check.output, position_of(c.text, c.needle, scene.string()));
    const CommandResult run = run_pdsim({"run", scene.string(), "--out", (dir / "out").string(), "--quiet"});
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_CONTAINS(run.output, c.message);
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  }
}

TEST(CheckAgreesWithRun, ARegionOnLatticePointsAndAPartialCutoutPass) {
  const std::string ok =
      tiny_scene() +
      "\n[[boundary]]\nname = \"dot\"\ntype = \"fixed\"\n"
      "region = { min = [0.0104, 0.0044], max = [0.0106, 0.0046] }\n"
      "[[body.cutout]]\nname = \"hole\"\nshape = \"circle\"\ncenter = [0.005, 0.005]\nsize = 0.002\n";
  EXPECT_NO_THROW(scene_from_text(ok));
}

}  // namespace
}  // namespace pdsim::test
