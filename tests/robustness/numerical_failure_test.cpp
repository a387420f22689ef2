// Numerical failure (issue "Robustness", item 2): a NaN or Inf in the
// displacement, velocity or force ends the run with exit 3 and a message
// naming the step, the point, its position and the field, whichever
// integrator runs: velocity_verlet (a real blow-up above the stable step,
// allowed on purpose), adr and cg_static (loads that overflow), and a test
// integrator that plants a bad value at a chosen point and step.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/util/format.hpp"
#include "robustness_support.hpp"

namespace pdsim::test {
namespace {

namespace fs = std::filesystem;

struct InProcess {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
};
InProcess simulation(const std::string& text, const std::vector<std::string>& overrides = {}) {
  InProcess r;
  r.scene = std::make_unique<Scene>(scene_from_text(text, overrides));
  RunOptions o;
  o.quiet = true;
  o.write_outputs = false;
  o.threads = 1;
  r.sim = std::make_unique<Simulation>(*r.scene, plugins(), o);
  return r;
}

// The message of the NumericalError a run throws ("" and a failure if none).
std::string numerical_error(Simulation& sim) {
  try {
    sim.run();
  } catch (const NumericalError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the run did not fail numerically";
  return "";
}

double stable_step_of(const std::string& text) {
  InProcess probe = simulation(text, {"solver.steps=0"});
  EXPECT_EQ(probe.sim->run(), 0);
  return probe.sim->summary().dt_stable;
}

// Above the stable step on purpose (solver.allow_unstable): the run goes on
// until the state is no longer finite, then stops at that very step, naming
// it, the point, its position, the field and the reason.
TEST(NumericalFailure, BlowUpAboveTheStableStepIsCaughtWithStepPointAndField) {
  const std::string text = tiny_scene();
  const double stable = stable_step_of(text);
  ASSERT_GT(stable, 0.0);
  const std::string dt = "solver.dt=" + format_real(1.3 * stable);
  InProcess run = simulation(text, {dt, "solver.allow_unstable=true", "solver.steps=100000"});
  const std::string msg = numerical_error(*run.sim);
  EXPECT_CONTAINS(msg, "numerical failure at step ");
  EXPECT_CONTAINS(msg, " at point ");
  EXPECT_CONTAINS(msg, "(x = ");
  EXPECT_CONTAINS(msg, ", y = ");
  EXPECT_TRUE(msg.find("displacement") != std::string::npos || msg.find("velocity") != std::string::npos ||
              msg.find("force") != std::string::npos)
      << msg;
  EXPECT_TRUE(msg.find(" is NaN") != std::string::npos || msg.find(" is +Inf") != std::string::npos ||
              msg.find(" is -Inf") != std::string::npos)
      << msg;
  EXPECT_CONTAINS(msg, "exceeds the stable step");
  EXPECT_CONTAINS(msg, "allow_unstable");
  // It stopped at the failing step, long before the configured end; the
  // step before it was still finite (or the run would have stopped there).
  const long step = std::stol(msg.substr(msg.find("at step ") + 8));
  EXPECT_GT(step, 1);
  EXPECT_LT(step, 100000);
  const RunSummary& s = run.sim->summary();
  EXPECT_EQ(s.status, "failed");
  EXPECT_EQ(s.steps_completed, step - 1);
  EXPECT_EQ(s.error, msg);
}

// Without allow_unstable the same dt is refused before any step (exit 2).
TEST(NumericalFailure, TheSameStepIsRefusedWithoutAllowUnstable) {
  const std::string text = tiny_scene();
  const double stable = stable_step_of(text);
  InProcess run = simulation(text, {"solver.dt=" + format_real(1.3 * stable)});
  EXPECT_THROW(run.sim->run(), InputError);
}

// Through the program: exit 3, and summary.json records the failure.
TEST(NumericalFailure, ProgramExitsWithThreeAndRecordsTheFailure) {
  ScratchDir dir("numerical-cli");
  const std::string text = tiny_scene();
  const double stable = stable_step_of(text);
  write_text(dir / "tiny.toml", text);
  const CommandResult r = run_pdsim({"run", (dir / "tiny.toml").string(), "--out", (dir / "out").string(), "--quiet",
                                     "--threads", "1", "--set", "solver.dt=" + format_real(1.3 * stable), "--set",
                                     "solver.allow_unstable=true", "--set", "solver.steps=100000"});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_CONTAINS(r.output, "numerical failure at step ");
  const auto s = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  EXPECT_EQ(s.at("status"), "failed");
  EXPECT_CONTAINS(s.at("error").get<std::string>(), "at point ");
  EXPECT_EQ(partial_files(dir / "out"), std::vector<std::string>{});
}

// The test integrator plants a bad value at one point at one step; the
// message names exactly that step, point, position and field.
struct Planted {
  const char* fault;
  const char* field_message;  // what check_finite calls it
};
void PrintTo(const Planted& p, std::ostream* os) {
  *os << p.fault;
}
class PlantedFault : public ::testing::TestWithParam<Planted> {};

TEST_P(PlantedFault, IsReportedAtItsStepPointPositionAndField) {
  const Planted p = GetParam();
  ScratchDir dir(std::string("numerical-planted-") + p.fault);
  const long at_step = 7, point = 23;
  const std::string text =
      edited(tiny_scene(), "type = \"velocity_verlet\"\nsteps = 20",
             "type = \"test_faulty\"\nsteps = 20\nat_step = 7\npoint = 23\nfault = \"" + std::string(p.fault) + "\"");
  write_text(dir / "tiny.toml", text);
  const CommandResult r =
      run_pdsim({"run", (dir / "tiny.toml").string(), "--out", (dir / "out").string(), "--quiet", "--threads", "1",
                 "--plugin-path", test_plugin_library("faulty_integrator").string()});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_CONTAINS(r.output, "numerical failure at step " + std::to_string(at_step) + " ");
  EXPECT_CONTAINS(r.output, p.field_message);
  EXPECT_CONTAINS(r.output, "at point " + std::to_string(point) + " ");
  // The position of that point: points are listed row-major; the tiny scene
  // has 3 clamp layers left of x = 0 and 23 points per row (3 + 20), so
  // point 23 is the first of the second row: x = -2.5 dx, y = 1.5 dx.
  EXPECT_CONTAINS(r.output, "(x = " + format_sig(-2.5e-3, 6) + ", y = " + format_sig(1.5e-3, 6) + ")");
  const auto s = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  EXPECT_EQ(s.at("status"), "failed");
  EXPECT_EQ(s.at("steps_completed").get<long>(), at_step - 1);
}

INSTANTIATE_TEST_SUITE_P(Fields, PlantedFault,
                         ::testing::Values(Planted{"nan_displacement", "displacement x is NaN"},
                                           Planted{"inf_velocity", "velocity y is +Inf"},
                                           Planted{"nan_force", "force x is NaN"}),
                         [](const auto& info) { return std::string(info.param.fault); });

// A static plate whose load overflows double precision: the static solvers
// stop with exit 3 instead of iterating on (or "converging") on garbage.
std::string overloaded_plate(const std::string& solver) {
  return edited(edited(tiny_scene(), "traction = [1.0e8, 0.0]", "traction = [1.0e300, 0.0]"),
                "type = \"velocity_verlet\"\nsteps = 20", solver);
}

TEST(NumericalFailure, AdrStopsOnAnOverflowingLoad) {
  InProcess run = simulation(overloaded_plate("type = \"adr\""));
  const std::string msg = numerical_error(*run.sim);
  EXPECT_CONTAINS(msg, "numerical failure at ");
  EXPECT_EQ(run.sim->summary().status, "failed");
}

TEST(NumericalFailure, CgStaticStopsOnAnOverflowingLoad) {
  InProcess run = simulation(overloaded_plate("type = \"cg_static\""));
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = numerical_error(*run.sim);
  EXPECT_CONTAINS(msg, "numerical failure at ");
  // Stopped at once, not after max_iterations (20000) of NaN arithmetic.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

// The explicit integrator with an overflowing load blows up as well: exit 3,
// not a run that "completes" with non-finite fields.
TEST(NumericalFailure, VelocityVerletStopsOnAnOverflowingLoad) {
  InProcess run = simulation(edited(tiny_scene(), "traction = [1.0e8, 0.0]", "traction = [1.0e300, 0.0]"));
  const std::string msg = numerical_error(*run.sim);
  EXPECT_CONTAINS(msg, "numerical failure at step ");
}

}  // namespace
}  // namespace pdsim::test
