// What `pdsim check` and `pdsim run` read (issue 18, item 11): /dev/zero
// died with bad_alloc (exit 1) and a directory read as an empty scene.  Only
// a regular file of at most 16 MiB is read; anything else is invalid input
// (exit 2) naming the path.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <fstream>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/scene/input_file.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

void expect_refused(const std::vector<std::string>& args, const std::string& path, const std::string& why) {
  const CommandResult r = run_pdsim(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, path);
  EXPECT_CONTAINS(r.output, why);
}

TEST(InputFiles, DevicesDirectoriesAndPipesAreRefusedWithExitTwo) {
  ScratchDir dir("input-files");
  if (fs::exists("/dev/zero")) {
    expect_refused({"check", "/dev/zero"}, "/dev/zero", "not a regular file");
    expect_refused({"run", "/dev/zero", "--out", (dir / "out").string()}, "/dev/zero", "not a regular file");
  }
  expect_refused({"check", dir.path().string()}, dir.path().string(), "is a directory");
  expect_refused({"study", dir.path().string()}, dir.path().string(), "is a directory");
  const fs::path fifo = dir / "scene.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused({"check", fifo.string()}, fifo.string(), "not a regular file");
  expect_refused({"check", (dir / "nosuch.toml").string()}, "nosuch.toml", "no such file");
}

TEST(InputFiles, AFileOverTheSizeLimitIsRefused) {
  ScratchDir dir("input-files-big");
  const fs::path big = dir / "big.toml";
  {
    std::ofstream out(big, std::ios::binary);
    out.seekp(static_cast<std::streamoff>(kMaxInputFileBytes));  // sparse: cheap on disk
    out.put('\n');
  }
  expect_refused({"check", big.string()}, big.string(), "more than the limit");
  const fs::path ok = dir / "ok.toml";
  write_text(ok, tiny_scene());
  EXPECT_EQ(read_input_file(ok.string(), "scene file"), tiny_scene());
}

}  // namespace
}  // namespace pdsim::test
