// Accepted silently before, now warned or refused (issue 18, item 10): a
// crack entirely outside the body (it breaks no bond), a probe line that
// leaves the body (rows of nan), and a self-crossing polygon (refused: its
// inside is not the outline the user meant).
#include <gtest/gtest.h>

#include "framework/test_helpers.hpp"
#include "pdsim/scene/body_checks.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

std::string warnings_of(const std::string& text) {
  const Scene scene = scene_from_text(text);
  std::string all;
  for (const auto& w : scene.warnings()) all.append(w).append("\n");
  return all;
}

TEST(GeometryWarnings, ACrackOutsideTheBodyIsWarned) {
  const std::string text = tiny_scene() + "\n[[crack]]\nname = \"far\"\nfrom = [0.1, 0.1]\nto = [0.2, 0.1]\n";
  const std::string w = warnings_of(text);
  EXPECT_CONTAINS(w, position_of(text, "[0.1, 0.1]") + ": crack 'far' lies entirely outside the body");
  const std::string inside = tiny_scene() + "\n[[crack]]\nfrom = [0.01, 0.0]\nto = [0.01, 0.004]\n";
  EXPECT_NOT_CONTAINS(warnings_of(inside), "crack");
}

TEST(GeometryWarnings, AProbeThatLeavesTheBodyIsWarned) {
  const std::string text =
      tiny_scene() + "\n[[output.probe]]\nname = \"long\"\nfrom = [0.0, 0.005]\nto = [0.04, 0.005]\n";
  const std::string w = warnings_of(text);
  EXPECT_CONTAINS(w, "probe 'long' leaves the body (");
  EXPECT_CONTAINS(w, position_of(text, "[0.0, 0.005]"));
  const std::string inside =
      tiny_scene() + "\n[[output.probe]]\nname = \"mid\"\nfrom = [0.0, 0.005]\nto = [0.02, 0.005]\n";
  EXPECT_NOT_CONTAINS(warnings_of(inside), "probe");
}

TEST(GeometryWarnings, ASelfCrossingPolygonIsRefused) {
  EXPECT_EQ(polygon_crossing({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), (std::pair<int, int>{-1, -1}));
  EXPECT_EQ(polygon_crossing({{0, 0}, {1, 0}, {2, 1}, {1, 2}, {1, 0.5}, {0, 1}}), (std::pair<int, int>{-1, -1}));
  EXPECT_EQ(polygon_crossing({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), (std::pair<int, int>{0, 2}));  // a bow tie
  const std::string text =
      edited(tiny_scene(), "shape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [0.02, 0.01]",
             "shape = \"polygon\"\nvertices = [[0.0, 0.0], [0.02, 0.01], [0.02, 0.0], [0.0, 0.01]]");
  const std::string msg = input_error_of([&] { scene_from_text(text); });
  EXPECT_CONTAINS(msg, position_of(text, "[[0.0, 0.0]") + ": key 'body.vertices': the polygon crosses itself");
}

}  // namespace
}  // namespace pdsim::test
