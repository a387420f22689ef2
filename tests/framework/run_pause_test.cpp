// The host's hooks for a driver that steps a run (RunOptions::pause, used by
// the Python module): where the run hands over, and how it stops.
#include <vector>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"

namespace pdsim::test {
namespace {

RunOptions no_outputs() {
  RunOptions o;
  o.quiet = true;
  o.threads = 1;
  o.write_outputs = false;
  return o;
}

TEST(RunPause, HandsOverAfterSetUpAndAtTheEndOfEveryStep) {
  const Scene scene = scene_from_text(tiny_scene());
  std::vector<long> seen;
  RunOptions o = no_outputs();
  o.pause = [&](long step) {
    seen.push_back(step);
    return true;
  };
  Simulation sim(scene, plugins(), o);
  EXPECT_EQ(sim.run(), kExitOk);
  std::vector<long> expected = {-1};
  for (long s = 0; s <= 20; ++s) expected.push_back(s);
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(sim.summary().status, "completed");
}

TEST(RunPause, FalseStopsTheRunAsAnInterruptDoes) {
  const Scene scene = scene_from_text(tiny_scene());
  RunOptions o = no_outputs();
  o.pause = [](long step) { return step < 5; };
  Simulation sim(scene, plugins(), o);
  EXPECT_EQ(sim.run(), kExitSigint);
  EXPECT_EQ(sim.summary().status, "interrupted");
  EXPECT_EQ(sim.summary().steps_completed, 5);
}

TEST(RunPause, BoundaryVelocityOfAnotherTypeIsRefusedByName) {
  const Scene scene = scene_from_text(tiny_scene());
  Simulation sim(scene, plugins(), no_outputs());
  sim.run();
  std::string message, unknown;
  try {
    sim.set_boundary_velocity("pull", 0.0, 1.0);
  } catch (const InputError& e) {
    message = e.what();
  }
  try {
    sim.set_boundary_velocity("top", 0.0, 1.0);
  } catch (const InputError& e) {
    unknown = e.what();
  }
  EXPECT_CONTAINS(message, "boundary 'pull' is not a velocity boundary");
  EXPECT_CONTAINS(unknown, "no boundary named 'top' (this scene has no velocity boundary)");
}

}  // namespace
}  // namespace pdsim::test
