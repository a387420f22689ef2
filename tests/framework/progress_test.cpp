// Progress lines tell the truth (issue 17, point 7): a converging solve's
// share done and time left follow its residual's decay towards the
// tolerance, not its iteration limit.
#include <gtest/gtest.h>

#include <cmath>

#include "pdsim/run/progress.hpp"

namespace pdsim::test {
namespace {

// A residual that falls by q per iteration, one iteration per second:
// from r0 = 1 to tol = 1e-8 takes K = log(1e8) / log(1/q) iterations, so
// after k of them K - k seconds are left, whatever max_iterations is.
TEST(Progress, TimeLeftFollowsTheResidualsDecay) {
  const double q = 0.9, tol = 1e-8;
  const double K = std::log(1.0 / tol) / std::log(1.0 / q);
  for (int k : {10, 50, 100}) {
    const double r = std::pow(q, k);
    EXPECT_NEAR(converged_fraction(1.0, r, tol), k / K, 1e-12);
    EXPECT_NEAR(converging_time_left(k * 1.0, 1.0, r, tol), K - k, 1e-9);
  }
}

TEST(Progress, NoDecayNoEstimate) {
  EXPECT_LT(converging_time_left(5.0, 1.0, 1.0, 1e-8), 0.0);           // not fallen yet
  EXPECT_LT(converging_time_left(5.0, 1.0, std::nan(""), 1e-8), 0.0);  // a solver that cannot see it
  EXPECT_LT(converging_time_left(5.0, -1.0, 0.5, 1e-8), 0.0);          // no first residual
  EXPECT_EQ(converged_fraction(1.0, 1e-9, 1e-8), 1.0);                 // converged
  EXPECT_EQ(converged_fraction(1.0, 2.0, 1e-8), 0.0);                  // risen above the first (ADR does)
}

}  // namespace
}  // namespace pdsim::test
