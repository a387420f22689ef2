#include "pdsim/model/subdomain.hpp"

#include <algorithm>
#include <cmath>

namespace pdsim {

std::vector<int> balanced_row_cuts(const std::vector<double>& row_weight, int ranks, int block, int min_rows) {
  const int rows = static_cast<int>(row_weight.size());
  const int blocks = (rows + block - 1) / block;
  const int min_blocks = std::max(1, (min_rows + block - 1) / block);
  // A partial last block counts for none: the last rank still gets min_rows.
  const int full_blocks = rows / block;
  if (full_blocks < ranks * min_blocks) return {};
  std::vector<double> before(static_cast<std::size_t>(blocks) + 1, 0.0);  // weight of the blocks before b
  for (int b = 0; b < blocks; ++b) {
    double w = 0.0;
    for (int j = b * block; j < std::min(rows, (b + 1) * block); ++j) w += row_weight[static_cast<std::size_t>(j)];
    before[static_cast<std::size_t>(b) + 1] = before[static_cast<std::size_t>(b)] + w;
  }
  const double total = before.back();
  std::vector<int> cut_block(static_cast<std::size_t>(ranks) + 1, 0);
  cut_block[static_cast<std::size_t>(ranks)] = blocks;
  for (int r = 1; r < ranks; ++r) {
    // The block edge nearest to r / ranks of the weight, leaving every rank
    // before and after this cut its minimum.
    const double target = total * r / ranks;
    const int lo = cut_block[static_cast<std::size_t>(r) - 1] + min_blocks;
    const int hi = full_blocks - (ranks - r) * min_blocks;
    int best = lo;
    for (int b = lo; b <= hi; ++b) {
      if (std::abs(before[static_cast<std::size_t>(b)] - target) <
          std::abs(before[static_cast<std::size_t>(best)] - target))
        best = b;
    }
    cut_block[static_cast<std::size_t>(r)] = best;
  }
  std::vector<int> cuts;
  for (int b : cut_block) cuts.push_back(std::min(rows, b * block));
  return cuts;
}

}  // namespace pdsim
