// Stable time step of explicit dynamics (theory.md §7):
//   dt_stable = 2 / sqrt(lambda_max(M^-1 K)).
// Lanczos on the linearised operator gives lambda_max itself (Ritz values
// approach it from below, so a 2 % margin is added); Gershgorin's row-sum
// bound is cheap and always safe, and serves as the fallback.
#include "pdsim/run/stable_step.hpp"

#include <cmath>
#include <cstdint>

#include "pdsim/util/eigen.hpp"

namespace pdsim {

namespace {

// The start vector's component at a lattice point: a hash of the point's
// global row and column (splitmix64), uniform in [-1, 1).  A function of
// the point alone, so that the subdomains of several ranks draw the
// vector of one process without a shared random stream.
double start_component(const Grid& g, std::ptrdiff_t c, int component) {
  std::uint64_t z =
      20261213u +
      0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(g.global_row(c)) * 2654435761ull * 4 +
                               static_cast<std::uint64_t>(g.i_of(c)) * 4 + static_cast<std::uint64_t>(component) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

}  // namespace

StableStep estimate_stable_step(Model& m) {
  const double rho = m.density;
  StableStep out;

  std::vector<double> bound, dgx, dgy;
  m.stiffness_rows(bound, dgx, dgy);
  double gmax = 0.0;
  for (auto c : m.points) {
    if (m.constrained[c] != (kConstrainX | kConstrainY)) gmax = std::max(gmax, bound[c]);
  }
  gmax = m.sums.max(gmax);
  out.gershgorin = gmax > 0 ? 2.0 / std::sqrt(gmax / rho) : 0.0;

  // Lanczos over the free components.
  const std::size_t cells = m.grid.cells();
  std::vector<double> qx(cells, 0.0), qy(cells, 0.0), px(cells, 0.0), py(cells, 0.0);
  std::vector<double> wx(cells), wy(cells), fx(cells), fy(cells);
  auto free_x = [&](std::ptrdiff_t c) { return !(m.constrained[c] & kConstrainX); };
  auto free_y = [&](std::ptrdiff_t c) { return !(m.constrained[c] & kConstrainY); };
  for (auto c : m.points) {
    if (free_x(c)) qx[c] = start_component(m.grid, c, 0);
    if (free_y(c)) qy[c] = start_component(m.grid, c, 1);
  }
  const double norm2 = m.sums.sum(m.grid, m.points, [&](std::ptrdiff_t c) { return qx[c] * qx[c] + qy[c] * qy[c]; });
  if (norm2 == 0.0) return out;
  const double inv = 1.0 / std::sqrt(norm2);
  for (auto c : m.points) {
    qx[c] *= inv;
    qy[c] *= inv;
  }
  constexpr int kSteps = 40;  // the largest Ritz value settles within ~1 % by then
  std::vector<double> alpha, beta;
  double b_prev = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    m.linear_force(qx.data(), qy.data(), fx.data(), fy.data());
    const double a = m.sums.sum(m.grid, m.points, [&](std::ptrdiff_t c) {
      wx[c] = free_x(c) ? -fx[c] / rho : 0.0;
      wy[c] = free_y(c) ? -fy[c] / rho : 0.0;
      return wx[c] * qx[c] + wy[c] * qy[c];
    });
    const double b2 = m.sums.sum(m.grid, m.points, [&](std::ptrdiff_t c) {
      wx[c] -= a * qx[c] + b_prev * px[c];
      wy[c] -= a * qy[c] + b_prev * py[c];
      return wx[c] * wx[c] + wy[c] * wy[c];
    });
    alpha.push_back(a);
    const double b = std::sqrt(b2);
    if (b <= 1e-12 * std::abs(a)) break;
    beta.push_back(b);
    for (auto c : m.points) {
      px[c] = qx[c];
      py[c] = qy[c];
      qx[c] = wx[c] / b;
      qy[c] = wy[c] / b;
    }
    b_prev = b;
  }
  const int n = static_cast<int>(alpha.size());
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    T(i, i) = alpha[i];
    if (i + 1 < n) T(i, i + 1) = T(i + 1, i) = beta[i];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(T, Eigen::EigenvaluesOnly);
  const double lmax = eig.eigenvalues().maxCoeff() * 1.02;
  if (lmax > 0) out.lanczos = 2.0 / std::sqrt(lmax);
  return out;
}

}  // namespace pdsim
