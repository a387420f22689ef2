// The `layers` microstructure (plugins/microstructure/layers/): grains as
// parallel bands, orientations cycled over them, and a bicrystal whose
// grain-boundary bonds are exactly those crossing the interface.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/microstructure.hpp"
#include "pdsim/model/model.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// The tiny scene (20 x 10 points, dx = 1 mm over [0, 20] x [0, 10] mm)
// with a [microstructure] section holding `keys`.
std::string layered_scene(const std::string& keys) {
  std::string text = tiny_scene();
  text.append("\n[microstructure]\ntype = \"layers\"\n").append(keys).append("\n");
  return text;
}

// The generator of a validated scene, called on our own points.
GrainMap generate(const std::string& keys, const std::vector<Vec2>& points, Box bounds) {
  const Scene scene = scene_from_text(layered_scene(keys));
  const Params micro = scene.section("microstructure");
  auto gen = plugins().create<Microstructure>(PluginKind::Microstructure, "layers", {micro, scene.context()});
  MicrostructureInput in;
  in.points = points;
  in.bounds = bounds;
  in.spacing = 1.0;
  in.horizon = 3.0;
  return gen->generate(in);
}

// Points at the cell centres of [0, nx] x [0, ny] with unit spacing.
std::vector<Vec2> cell_centres(int nx, int ny) {
  std::vector<Vec2> p;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) p.push_back({i + 0.5, j + 0.5});
  }
  return p;
}

const Box kBox{{0.0, 0.0}, {10.0, 4.0}};

TEST(LayersMicrostructure, IsRegistered) {
  const RegisteredPlugin* p = plugins().find(PluginKind::Microstructure, "layers");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->library_path.filename(), "libpdsim_layers.so");
  for (const char* key : {"direction", "count", "orientation_deg", "interfaces"}) {
    EXPECT_NE(p->descriptor.schema.find(key), nullptr) << key;
  }
}

TEST(LayersMicrostructure, TwoBandsAlongXSplitAtTheMiddle) {
  const auto points = cell_centres(10, 4);
  const GrainMap map = generate("orientation_deg = [0.0, 45.0]", points, kBox);
  ASSERT_EQ(map.grain.size(), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_EQ(map.grain[k], points[k].x < 5.0 ? 0 : 1) << "x = " << points[k].x;
  }
  EXPECT_EQ(map.orientation_deg, (std::vector<double>{0.0, 45.0}));
  // Seeds: the centre of each band, halfway up.
  ASSERT_EQ(map.seeds.size(), 2u);
  EXPECT_DOUBLE_EQ(map.seeds[0].x, 2.5);
  EXPECT_DOUBLE_EQ(map.seeds[1].x, 7.5);
  EXPECT_DOUBLE_EQ(map.seeds[0].y, 2.0);
}

TEST(LayersMicrostructure, BandsAlongYAndOrientationsCycle) {
  const auto points = cell_centres(10, 4);
  const GrainMap map = generate("direction = \"y\"\ncount = 4\norientation_deg = [10.0, -20.0, 30.0]", points, kBox);
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_EQ(map.grain[k], static_cast<int>(std::floor(points[k].y))) << "y = " << points[k].y;
  }
  // Three orientations over four bands: the first comes round again.
  EXPECT_EQ(map.orientation_deg, (std::vector<double>{10.0, -20.0, 30.0, 10.0}));
}

TEST(LayersMicrostructure, OneOrientationMakesEveryBandAlike) {
  const GrainMap map = generate("count = 3\norientation_deg = [15.0]", cell_centres(10, 4), kBox);
  EXPECT_EQ(map.orientation_deg, (std::vector<double>{15.0, 15.0, 15.0}));
  EXPECT_EQ(std::set<int>(map.grain.begin(), map.grain.end()), (std::set<int>{0, 1, 2}));
}

TEST(LayersMicrostructure, InterfacesPlaceTheBoundaries) {
  const auto points = cell_centres(10, 4);
  const GrainMap map = generate("count = 3\ninterfaces = [2.0, 7.0]\norientation_deg = [0.0, 30.0]", points, kBox);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k].x;
    EXPECT_EQ(map.grain[k], x < 2.0 ? 0 : x < 7.0 ? 1 : 2) << "x = " << x;
  }
  EXPECT_EQ(map.orientation_deg, (std::vector<double>{0.0, 30.0, 0.0}));
  EXPECT_DOUBLE_EQ(map.seeds[1].x, 4.5);
}

TEST(LayersMicrostructure, PointsOutsideTheBodyJoinTheNearestBand) {
  // Fictitious layers lie outside the body's bounds.
  const std::vector<Vec2> points = {{-1.5, 2.0}, {11.5, 2.0}, {3.0, -1.0}, {8.0, 5.0}};
  const GrainMap map = generate("orientation_deg = [0.0, 45.0]", points, kBox);
  EXPECT_EQ(map.grain, (std::vector<int>{0, 1, 0, 1}));
}

TEST(LayersMicrostructure, PointOnABoundaryJoinsTheUpperBand) {
  const GrainMap map = generate("orientation_deg = [0.0, 45.0]", {{5.0, 1.0}, {4.999, 1.0}}, kBox);
  EXPECT_EQ(map.grain, (std::vector<int>{1, 0}));
}

std::vector<std::string> scene_errors(const std::string& keys) {
  try {
    scene_from_text(layered_scene(keys));
  } catch (const InputError& e) {
    return e.messages();
  }
  ADD_FAILURE() << "accepted: " << keys;
  return {};
}

TEST(LayersMicrostructure, SceneErrorsAreLocated) {
  {
    const std::string keys = "orientation_deg = [0.0, 45.0]\ndirection = \"z\"";
    const auto e = scene_errors(keys);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind(position_of(layered_scene(keys), "\"z\""), 0), 0u) << e[0];
    EXPECT_CONTAINS(e[0], "microstructure.direction");
  }
  {
    const auto e = scene_errors("count = 2");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_CONTAINS(e[0], "missing required key 'microstructure.orientation_deg'");
  }
  {
    const auto e = scene_errors("count = 0\norientation_deg = [0.0]");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_CONTAINS(e[0], "microstructure.count");
  }
  {
    const auto e = scene_errors("orientation_deg = []");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_CONTAINS(e[0], "microstructure.orientation_deg");
  }
}

TEST(LayersMicrostructure, InterfacesMustMatchCountAndIncrease) {
  {
    const std::string keys = "count = 2\ninterfaces = [0.005, 0.012]\norientation_deg = [0.0]";
    const auto e = scene_errors(keys);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind(position_of(layered_scene(keys), "2\ninterfaces"), 0), 0u) << e[0];
    EXPECT_CONTAINS(e[0], "microstructure.count");
    EXPECT_CONTAINS(e[0], "count = 3");
  }
  {
    const auto e = scene_errors("count = 3\ninterfaces = [0.012, 0.005]\norientation_deg = [0.0]");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_CONTAINS(e[0], "microstructure.interfaces");
    EXPECT_CONTAINS(e[0], "increasing");
  }
}

TEST(LayersMicrostructure, InterfaceOutsideTheBodyFailsTheBuild) {
  const Scene scene = scene_from_text(layered_scene("interfaces = [0.05]\norientation_deg = [0.0, 45.0]"));
  try {
    Model::build(scene, plugins(), ModelNeeds{});
    FAIL() << "built a band with no point";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "microstructure.interfaces");
    EXPECT_CONTAINS(e.what(), "outside the body");
  }
}

// Bicrystal: 20 x 10 points, the interface at x = 10 mm between columns 9
// and 10.  Bonds joining the two grains are exactly the bonds crossing
// that line: an offset (di, dj) crosses it from |di| columns on each of the
// 10 - |dj| rows where both ends exist, counted from both ends.
TEST(LayersMicrostructure, BicrystalHasTheGrainBoundaryBondsOfItsInterface) {
  auto m = model_from_text(layered_scene("orientation_deg = [0.0, 45.0]\ncount = 2"));
  const Grid& g = m->grid;
  ASSERT_EQ(m->material_points(), 200u);
  EXPECT_EQ(m->orientation_deg, (std::vector<double>{0.0, 45.0}));

  const double interface_x = 0.01;
  std::size_t across = 0;
  for (auto c : m->points) {
    const Vec2 x = g.position(c);
    EXPECT_EQ(m->grain_of(c), x.x < interface_x ? 0 : 1) << "x = " << x.x;  // fictitious clamp layers: grain 0
    for (int o = 0; o < m->bonds.stencil.size(); ++o) {
      const auto j = c + m->bonds.stencil.lin[o];
      if (!g.exists(j)) continue;
      if (m->grain_of(j) != m->grain_of(c)) {
        ++across;
        EXPECT_TRUE((x.x < interface_x) != (g.position(j).x < interface_x)) << "a boundary bond not crossing x = 10 mm";
      }
    }
  }
  std::size_t expected = 0;
  const Stencil& st = m->bonds.stencil;
  for (int o = 0; o < st.size(); ++o) expected += std::abs(st.di[o]) * (10 - std::abs(st.dj[o]));
  EXPECT_GT(across, 0u);
  EXPECT_EQ(across, expected);

  // Both grains reached the material, and the model reports them.
  EXPECT_EQ(m->material->grain_count(), 2);
  bool reported = false;
  for (const auto& [name, value] : m->figures) {
    if (name == "grains") {
      reported = true;
      EXPECT_EQ(value, 2.0);
    }
  }
  EXPECT_TRUE(reported);
}

TEST(LayersMicrostructure, ThinBandsDrawTheGrainSizeWarning) {
  // One-column bands hold 10 points, fewer than a horizon's pi m^2 = 28.
  auto m = model_from_text(layered_scene("count = 20\norientation_deg = [0.0, 45.0]"));
  bool warned = false;
  for (const auto& w : m->warnings) warned = warned || w.find("fewer points than a horizon") != std::string::npos;
  EXPECT_TRUE(warned);
  // Ten-column bands do not.
  auto wide = model_from_text(layered_scene("count = 2\norientation_deg = [0.0, 45.0]"));
  for (const auto& w : wide->warnings) EXPECT_EQ(w.find("fewer points than a horizon"), std::string::npos) << w;
}

TEST(LayersMicrostructure, PluginsCommandPrintsItsParameters) {
  const CommandResult r = run_pdsim({"plugins", "layers"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "microstructure plugin 'layers'");
  EXPECT_CONTAINS(r.output, "libpdsim_layers.so");
  for (const char* key : {"direction", "count", "orientation_deg", "interfaces", "deg", "required"}) {
    EXPECT_CONTAINS(r.output, key);
  }
}

}  // namespace
}  // namespace pdsim::test
