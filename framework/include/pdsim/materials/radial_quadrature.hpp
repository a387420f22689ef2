#pragma once
// The radial part of a continuum bond integral, integral_0^delta f(r) dr,
// for energy terms whose weight depends on the bond length
// (EnergyTerm::length_dependent): Gauss-Legendre with 8 nodes, exact for
// polynomials in r up to degree 15 (a conical micromodulus times r^2 is a
// cubic), and to rounding for the smooth profiles a material might use.
#include <array>
#include <cmath>
#include <numbers>

namespace pdsim {

struct RadialRule {
  static constexpr int kNodes = 8;
  std::array<double, kNodes> x{}, w{};  // nodes in (0, 1), weights summing to 1
};

inline const RadialRule& radial_rule() {
  static const RadialRule rule = [] {
    RadialRule r;
    constexpr int n = RadialRule::kNodes;
    for (int i = 0; i < n; ++i) {
      // Newton's method on the Legendre polynomial P_n from the usual guess.
      double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-16) break;
      }
      r.x[i] = 0.5 * (1.0 + t);
      r.w[i] = 1.0 / ((1.0 - t * t) * dp * dp);  // 2 / ((1 - t^2) P_n'^2), halved for [0, 1]
    }
    return r;
  }();
  return rule;
}

// integral_0^delta f(r) dr.
template <class F>
double radial_integral(double delta, F&& f) {
  const RadialRule& rule = radial_rule();
  double sum = 0.0;
  for (int i = 0; i < RadialRule::kNodes; ++i) sum += rule.w[i] * f(delta * rule.x[i]);
  return delta * sum;
}

}  // namespace pdsim
