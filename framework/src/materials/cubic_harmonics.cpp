#include "pdsim/materials/cubic_harmonics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/util/max_min_lp.hpp"

namespace pdsim {
namespace {

// The LP grid: psi_i = i pi / (4 N), i = 0..N, on [0, pi/4] (0.25 deg). The
// trapezoid weights of this grid give every cos(4 k psi), 2 <= k <= 8, a zero
// mean, so no combination is positive at every sample and the LP is bounded.
constexpr int kGridIntervals = 180;
// The minimum is checked on a grid this many times finer.
constexpr int kCheckRefinement = 8;

}  // namespace

double CubicBondShape::harmonics(double psi) const {
  double sum = 0.0;
  for (int k = 2; k <= K; ++k) sum += c[k - 2] * std::cos(4.0 * k * psi);
  return sum;
}

double CubicBondShape::value(double psi) const {
  const double paper = b1 + b2 * cubic_factor(psi);
  return K > 1 ? paper + harmonics(psi) : paper;
}

double CubicBondShape::minimum() const {
  const int n = kGridIntervals * kCheckRefinement;
  double low = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) low = std::min(low, value(0.25 * std::numbers::pi * i / n));
  return low;
}

bool CubicBondShape::acceptable() const {
  return minimum() >= kHarmonicsMinOverMean * mean();
}

CubicBondShape fit_cubic_harmonics(double b1, double b2, int K) {
  CubicBondShape s;
  s.b1 = b1;
  s.b2 = b2;
  s.K = K;
  if (K <= 1) return s;
  // In units of mean b, so that the simplex works on numbers of order 1.
  const double scale = std::abs(s.mean()) > 0.0 ? std::abs(s.mean()) : 1.0;
  std::vector<double> base(kGridIntervals + 1);
  std::vector<std::vector<double>> columns(K - 1, std::vector<double>(kGridIntervals + 1));
  for (int i = 0; i <= kGridIntervals; ++i) {
    const double psi = 0.25 * std::numbers::pi * i / kGridIntervals;
    base[i] = (b1 + b2 * cubic_factor(psi)) / scale;
    for (int k = 2; k <= K; ++k) columns[k - 2][i] = std::cos(4.0 * k * psi);
  }
  const MaxMinResult r = maximise_minimum(base, columns);
  s.c.resize(K - 1);
  for (int k = 0; k < K - 1; ++k) s.c[k] = r.coefficients[k] * scale;
  return s;
}

CubicBondShape choose_cubic_harmonics(double b1, double b2) {
  std::vector<CubicBondShape> fits;
  for (int K = 1; K <= kMaxCubicHarmonics; ++K) {
    fits.push_back(fit_cubic_harmonics(b1, b2, K));
    if (fits.back().acceptable()) return fits.back();
  }
  for (const CubicBondShape& s : fits) {
    if (s.minimum() > 0.0) return s;
  }
  return fits.back();
}

}  // namespace pdsim
