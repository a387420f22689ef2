// solver.end_time (issue 17, point 4): dynamics end at a simulated time
// instead of a step count, so that runs whose stable steps differ end at the
// same time (theory.md §7).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pdsim/core/errors.hpp"
#include "pdsim/util/format.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

std::string plate(const std::string& material, const std::string& solver) {
  return "[scene]\nthickness = 1.0e-3\n[lattice]\nspacing = 1.0e-3\nhorizon_factor = 3.0\n"
         "[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [0.02, 0.01]\n[material]\n" +
         material +
         "[[boundary]]\nname = \"left\"\ntype = \"velocity\"\nside = \"left\"\nvelocity = [-1.0, 0.0]\n"
         "[[boundary]]\nname = \"right\"\ntype = \"velocity\"\nside = \"right\"\nvelocity = [1.0, 0.0]\n"
         "[solver]\ntype = \"velocity_verlet\"\n" +
         solver + "[output]\nframes = false\n";
}

const std::string kSteel = "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3\ndensity = 7800.0\n";
// Four times the stiffness: a stable step half as long.
const std::string kStiff = "type = \"osb_isotropic\"\nyoungs_modulus = 800e9\npoisson_ratio = 0.3\ndensity = 7800.0\n";

std::string input_error(const std::string& text) {
  try {
    scene_from_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Two materials whose stable steps differ by a factor of two end at the
// same simulated time, with steps = ceil(T / (0.8 dt_stable)) each and a dt
// that never exceeds 0.8 dt_stable.
TEST(Dynamics, EndTimeEndsEveryMaterialAtTheSameTime) {
  const double T = 2.0e-6;
  for (const std::string* m : {&kSteel, &kStiff}) {
    InProcessRun r = run_in_process(plate(*m, "end_time = " + format_real(T) + "\n"));
    ASSERT_EQ(r.code, 0);
    const RunSummary& s = r.summary();
    const double dt_default = 0.8 * s.dt_stable;
    EXPECT_EQ(s.steps, static_cast<long>(std::ceil(T / dt_default)));
    EXPECT_LE(s.dt, dt_default * (1 + 1e-12));
    EXPECT_NEAR(s.time, T, 1e-12 * T);
    EXPECT_EQ(s.steps_completed, s.steps);
  }
  InProcessRun a = run_in_process(plate(kSteel, "end_time = 2.0e-6\n"));
  InProcessRun b = run_in_process(plate(kStiff, "end_time = 2.0e-6\n"));
  EXPECT_GT(b.summary().steps, a.summary().steps);  // the stiff one needed more, shorter steps
}

// A configured dt is kept: the run stops at the first step reaching T.
TEST(Dynamics, EndTimeWithAGivenStepStopsAtTheFirstStepReachingIt) {
  InProcessRun r = run_in_process(plate(kSteel, "end_time = 1.0e-6\ndt = 3.0e-8\n"));
  ASSERT_EQ(r.code, 0);
  const RunSummary& s = r.summary();
  EXPECT_EQ(s.dt, 3.0e-8);
  EXPECT_GE(s.time, 1.0e-6);
  EXPECT_LT(s.time - s.dt, 1.0e-6);
}

// Exactly one of steps and end_time: both, or neither, is an input error
// naming the dotted key.
TEST(Dynamics, StepsAndEndTimeAreExclusive) {
  const std::string both = input_error(plate(kSteel, "steps = 10\nend_time = 1e-6\n"));
  EXPECT_NE(both.find("solver.end_time"), std::string::npos) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string neither = input_error(plate(kSteel, ""));
  EXPECT_NE(neither.find("solver.steps"), std::string::npos) << neither;
  EXPECT_NE(neither.find("end_time"), std::string::npos) << neither;
}

}  // namespace
}  // namespace pdsim::test
