// Global sums (pdsim/model/global_sum.hpp, docs/mpi.md "Global sums"): the
// rows of a lattice split between processes at block edges, each process's
// block partials gathered in rank order, give the bits of one process
// summing the whole lattice; a split that does not start at a block edge is
// a logic error.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "pdsim/model/global_sum.hpp"

namespace pdsim::test {
namespace {

constexpr int kNx = 13, kNy = 6 * kRowsPerSumBlock;

Grid full_lattice() {
  Grid g(kNx, kNy, 2, 1.0, {0.0, 0.0});
  for (int j = 0; j < kNy; ++j) {
    for (int i = 0; i < kNx; ++i) {
      if ((i * 7 + j * 3) % 5 != 0) g.set_kind(g.index(i, j), PointKind::Material);  // holes in some rows
    }
  }
  return g;
}

// Values of very different magnitudes, so that the order of the additions
// shows in the last bits.
double value_at(const Grid& g, std::ptrdiff_t c) {
  const int i = g.i_of(c), j = g.j_of(c);
  return std::ldexp(1.0 + 0.1 * i, (i * 11 + j * 5) % 40 - 20) * ((i + j) % 2 ? 1.0 : -1.0);
}

std::vector<std::ptrdiff_t> points_in_rows(const Grid& g, int first, int end) {
  std::vector<std::ptrdiff_t> out;
  for (auto c : g.points()) {
    if (g.j_of(c) >= first && g.j_of(c) < end) out.push_back(c);
  }
  return out;
}

TEST(GlobalSum, RowsSplitBetweenRanksAddUpToTheBitsOfOneProcess) {
  const Grid g = full_lattice();
  const auto all = g.points();
  const GlobalSum one(0, 0, kNy);
  const double whole = one.sum(g, all, [&](std::ptrdiff_t c) { return value_at(g, c); });

  // Three "ranks" with bands of 1, 2 and 3 blocks; every rank's partials,
  // concatenated in rank order, are what MPI_Allgatherv gives each of them.
  const int cuts[] = {0, kRowsPerSumBlock, 3 * kRowsPerSumBlock, kNy};
  std::vector<GlobalSum> ranks;
  std::vector<std::vector<double>> partials(3);
  for (int r = 0; r < 3; ++r) {
    ranks.emplace_back(0, cuts[r], cuts[r + 1] - cuts[r]);
    const int rank = r;
    ranks.back().set_ranks(
        [&partials, rank](const std::vector<double>& mine) {
          partials[static_cast<std::size_t>(rank)] = mine;
          std::vector<double> gathered;
          for (const auto& p : partials) gathered.insert(gathered.end(), p.begin(), p.end());
          return gathered;
        },
        nullptr);
  }
  // The first two ranks record their partials (their own totals are partial
  // until every rank has), the last one sees all of them.
  std::vector<double> totals;
  for (int r = 0; r < 3; ++r) {
    const auto mine = points_in_rows(g, cuts[r], cuts[r + 1]);
    totals.push_back(ranks[static_cast<std::size_t>(r)].sum(g, mine, [&](std::ptrdiff_t c) { return value_at(g, c); }));
  }
  EXPECT_EQ(totals[2], whole);
  EXPECT_EQ(ranks[0].blocks(), 1);
  EXPECT_EQ(ranks[2].blocks(), 3);
}

TEST(GlobalSum, ManyTermsKeepTheirOwnTotals) {
  const Grid g = full_lattice();
  const GlobalSum one(0, 0, kNy);
  const auto t = one.over<2>(g, g.points(), [&](std::ptrdiff_t c, std::array<double, 2>& a) {
    a[0] = 1.0;
    a[1] = 2.0 * value_at(g, c);
  });
  EXPECT_EQ(t[0], static_cast<double>(g.points().size()));
  EXPECT_EQ(t[1], 2.0 * one.sum(g, g.points(), [&](std::ptrdiff_t c) { return value_at(g, c); }));
}

TEST(GlobalSum, AProcessMustStartAtABlockEdge) {
  EXPECT_THROW(GlobalSum(0, 1, kRowsPerSumBlock), std::logic_error);
}

}  // namespace
}  // namespace pdsim::test
