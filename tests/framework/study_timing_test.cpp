// Honest timings in studies (issue 17, point 5): medians, which cases may
// be called faster, identical results; and `repeat` end to end.
#include <gtest/gtest.h>

#include <cmath>

#include "pdsim/study/timing.hpp"

namespace pdsim::test {
namespace {

ResultTable table(const std::vector<std::vector<std::string>>& rows) {
  ResultTable t;
  t.columns = {"case",         "name",         "status", "wall_seconds", "wall_seconds_min", "wall_seconds_max",
               "field_rel_l2", "max_abs_error"};
  t.rows = rows;
  return t;
}

TEST(StudyTiming, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

// Under 0.5 s, overlapping ranges: not faster.  Disjoint ranges, or runs
// above 0.5 s: no note.
TEST(StudyTiming, OverlappingShortRunsAreNotCalledFaster) {
  const auto notes = timing_notes(table({{"1", "a", "completed", "0.30", "0.25", "0.40", "0.1", "1e-9"},
                                         {"2", "b", "completed", "0.35", "0.33", "0.45", "0.2", "2e-9"},
                                         {"3", "c", "completed", "0.10", "0.09", "0.11", "0.3", "3e-9"},
                                         {"4", "d", "completed", "2.0", "1.0", "3.0", "0.4", "4e-9"},
                                         {"5", "e", "completed", "2.5", "1.5", "3.5", "0.5", "5e-9"}}));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("cases 1 (a) and 2 (b)"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("neither is faster"), std::string::npos) << notes[0];
}

TEST(StudyTiming, IdenticalResultsAreNamed) {
  const auto notes =
      identical_result_notes(table({{"1", "osb", "completed", "1", "1", "1", "0.0512", "3.1e-9"},
                                    {"2", "bb", "completed", "1", "1", "1", "0.0512000000000001", "3.1e-9"},
                                    {"3", "cubic", "completed", "1", "1", "1", "0.0513", "3.1e-9"}}));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("cases 1 (osb) and 2 (bb) give identical results"), std::string::npos) << notes[0];
}

}  // namespace
}  // namespace pdsim::test
