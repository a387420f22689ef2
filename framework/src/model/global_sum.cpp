#include "pdsim/model/global_sum.hpp"

#include <stdexcept>
#include <string>

namespace pdsim {

GlobalSum::GlobalSum(int grid_row0, int first_row, int rows)
    : grid_row0_(grid_row0),
      first_block_(first_row / kRowsPerSumBlock),
      blocks_((first_row + rows + kRowsPerSumBlock - 1) / kRowsPerSumBlock - first_row / kRowsPerSumBlock) {
  if (first_row % kRowsPerSumBlock != 0) {
    throw std::logic_error("GlobalSum: a process's rows must start at a block edge (row " + std::to_string(first_row) +
                           ")");
  }
}

void GlobalSum::set_ranks(Gather gather, Max max) {
  gather_ = std::move(gather);
  max_ = std::move(max);
}

int GlobalSum::block_of(int local_row) const {
  const int b = (local_row + grid_row0_) / kRowsPerSumBlock - first_block_;
  if (b < 0 || b >= blocks_) throw std::logic_error("GlobalSum: a point outside this process's rows");
  return b;
}

std::vector<double> GlobalSum::combine(const std::vector<double>& partials, int K) const {
  const std::size_t k = static_cast<std::size_t>(K);
  std::vector<double> totals(k, 0.0);
  auto add_in_order = [&](const std::vector<double>& all) {
    for (std::size_t b = 0; b < all.size() / k; ++b) {
      for (std::size_t q = 0; q < k; ++q) totals[q] += all[b * k + q];
    }
  };
  if (gather_) {
    add_in_order(gather_(partials));
  } else {
    add_in_order(partials);
  }
  return totals;
}

}  // namespace pdsim
