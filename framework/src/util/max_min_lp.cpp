#include "pdsim/util/max_min_lp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdsim {

// With m0 = min_i base_i and t = m0 + tau (tau >= 0, since c = 0 already
// reaches m0), c_k = p_k - q_k (p, q >= 0), the LP is in the canonical form
//   max tau  s.t.  tau - sum_k (p_k - q_k) col_k[i] + slack_i = base_i - m0 >= 0,
// whose slack basis is feasible at the origin: no phase one is needed.
MaxMinResult maximise_minimum(const std::vector<double>& base, const std::vector<std::vector<double>>& columns) {
  const std::size_t rows = base.size(), K = columns.size();
  const std::size_t nvar = 1 + 2 * K;         // tau, p_1..p_K, q_1..q_K
  const std::size_t width = nvar + rows + 1;  // variables, slacks, right-hand side
  const double m0 = *std::min_element(base.begin(), base.end());
  std::vector<double> T((rows + 1) * width, 0.0);
  auto at = [&](std::size_t r, std::size_t c) -> double& { return T[r * width + c]; };
  std::vector<std::size_t> basis(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    at(i, 0) = 1.0;
    for (std::size_t k = 0; k < K; ++k) {
      at(i, 1 + k) = -columns[k][i];
      at(i, 1 + K + k) = columns[k][i];
    }
    at(i, nvar + i) = 1.0;
    at(i, width - 1) = base[i] - m0;
    basis[i] = nvar + i;
  }
  // Objective row: reduced costs of "max tau" (a negative entry may enter).
  at(rows, 0) = -1.0;
  // Reduced costs and pivots below these count as zero (the data are of
  // order 1: the caller scales them).
  constexpr double eps = 1e-12, pivot_eps = 1e-9;
  for (int iter = 0; iter < 100000; ++iter) {
    // Bland: the lowest-index column with a negative reduced cost enters.
    std::size_t enter = width;
    for (std::size_t c = 0; c + 1 < width; ++c) {
      if (at(rows, c) < -eps) {
        enter = c;
        break;
      }
    }
    if (enter == width) break;
    std::size_t leave = rows;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < rows; ++r) {
      const double a = at(r, enter);
      if (a > pivot_eps) {
        const double ratio = at(r, width - 1) / a;
        if (ratio < best - eps || (ratio <= best + eps && leave < rows && basis[r] < basis[leave])) {
          best = std::min(best, ratio);
          leave = r;
        }
      }
    }
    if (leave == rows) return {std::vector<double>(K, 0.0), std::numeric_limits<double>::infinity(), false};
    const double pivot = at(leave, enter);
    for (std::size_t c = 0; c < width; ++c) at(leave, c) /= pivot;
    for (std::size_t r = 0; r <= rows; ++r) {
      const double f = at(r, enter);
      if (r == leave || f == 0.0) continue;
      for (std::size_t c = 0; c < width; ++c) at(r, c) -= f * at(leave, c);
    }
    basis[leave] = enter;
  }
  std::vector<double> x(nvar, 0.0);
  for (std::size_t r = 0; r < rows; ++r) {
    if (basis[r] < nvar) x[basis[r]] = at(r, width - 1);
  }
  MaxMinResult out;
  out.coefficients.resize(K);
  for (std::size_t k = 0; k < K; ++k) out.coefficients[k] = x[1 + k] - x[1 + K + k];
  // The minimum recomputed from the coefficients, not read off the tableau.
  out.minimum = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < rows; ++i) {
    double v = base[i];
    for (std::size_t k = 0; k < K; ++k) v += out.coefficients[k] * columns[k][i];
    out.minimum = std::min(out.minimum, v);
  }
  return out;
}

}  // namespace pdsim
