// Every scene shipped under share/scenes/ (paper, examples, benchmarks and
// the quickstart) validates against the real plugins: a renamed key or a
// plugin parameter change cannot silently break a file users start from.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

TEST(ShippedScenes, EveryShippedSceneIsValid) {
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(source_path("share/scenes"))) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_scene(e.path().string(), {}, plugins()));
    ++count;
  }
  // quickstart, the paper's scenes, the examples and the scale benchmark.
  EXPECT_GE(count, 8);
}

}  // namespace
}  // namespace pdsim::test
