// Moment-matching surface correction (theory.md §5.2; this project's own,
// not in the paper).
//
// The energy method (theory.md §5.1) corrects a point for two uniaxial
// strains and combines them on an ellipse, so the shear-normal coupling of a
// rotated crystal is never corrected.  Here every point gets angular weights
// h_k (dilatation) and g_k (bond energy) whose second and fourth moments over
// its own family match the continuum: the linearised dilatation is tr(eps)
// and the point's energy is exact for every homogeneous strain, at every
// orientation, next to free surfaces, cut-outs, pre-crack faces and grain
// boundaries (where beta_kj is the bond's own constant and the target is the
// point's own grain).
//
// Set-up cost: points whose family is complete and of one grain share one
// solve per grain; the others solve a 3 x 3 and a 5 x 5 system each.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "moment_solve.hpp"
#include "pdsim/interfaces/corrections.hpp"
#include "pdsim/materials/radial_quadrature.hpp"

namespace pdsim {
namespace {

using moment::FamilyMoments;
using moment::PointSolution;
using moment::Target;

// Fourth moments N(n) at angle phi.
void fourth_moments(double nx, double ny, double* n4) {
  n4[0] = nx * nx * nx * nx;
  n4[1] = nx * nx * nx * ny;
  n4[2] = nx * nx * ny * ny;
  n4[3] = nx * ny * ny * ny;
  n4[4] = ny * ny * ny * ny;
}

// T = sum over the energy terms of the moments of the model's own bulk
// continuum: h int_0^delta int beta_t(phi, r) r^2 N(n) dphi dr for a
// continuum term, h delta^3/3 int beta_t(phi) N(n) dphi when beta_t does not
// depend on the bond length (the trapezoidal rule is exact for these
// trigonometric polynomials), or the sum over a complete bulk family for a
// term that lives on lattice directions (bb_cubic's Type-2 bonds).
Target grain_target(const CorrectionInput& in, int grain) {
  constexpr int kPoints = 720;
  Target T{};
  const std::size_t nterms = in.terms.size();
  const Stencil& st = in.stencil;
  for (std::size_t t = 0; t < nterms; ++t) {
    std::vector<double> G(nterms, 0.0);
    G[t] = 1.0;
    double n4[5];
    if (in.terms[t].continuum_reference && in.terms[t].length_dependent) {
      const double scale = in.thickness * 2.0 * std::numbers::pi / kPoints;
      for (int i = 0; i < kPoints; ++i) {
        const double phi = 2.0 * std::numbers::pi * i / kPoints;
        fourth_moments(std::cos(phi), std::sin(phi), n4);
        const double beta =
            radial_integral(in.horizon, [&](double r) { return r * r * in.bond_constant(phi, r, grain, grain, G); });
        for (int m = 0; m < 5; ++m) T[m] += scale * beta * n4[m];
      }
    } else if (in.terms[t].continuum_reference) {
      const double scale = in.thickness * std::pow(in.horizon, 3) / 3.0 * 2.0 * std::numbers::pi / kPoints;
      for (int i = 0; i < kPoints; ++i) {
        const double phi = 2.0 * std::numbers::pi * i / kPoints;
        fourth_moments(std::cos(phi), std::sin(phi), n4);
        const double beta = in.bond_constant(phi, in.horizon, grain, grain, G);
        for (int m = 0; m < 5; ++m) T[m] += scale * beta * n4[m];
      }
    } else {
      for (int o = 0; o < st.size(); ++o) {
        fourth_moments(st.nx[o], st.ny[o], n4);
        const double beta = in.bond_constant(st.phi[st.canonical[o]], st.length[o], grain, grain, G);
        for (int m = 0; m < 5; ++m) T[m] += beta * st.weight[o] * st.length[o] * n4[m];
      }
    }
  }
  return T;
}

// beta_kj of every offset for one (lower grain, higher grain) pair, with
// every term factor 1: the same constant the bond coefficients start from.
std::vector<double> pair_constants(const CorrectionInput& in, int glo, int ghi) {
  const Stencil& st = in.stencil;
  const std::vector<double> G(in.terms.size(), 1.0);
  std::vector<double> beta(st.size());
  for (int o = 0; o < st.size(); ++o) beta[o] = in.bond_constant(st.phi[st.canonical[o]], st.length[o], glo, ghi, G);
  return beta;
}

class MomentCorrection final : public SurfaceCorrection {
 public:
  PointFactors compute(const CorrectionInput& in) const override {
    const Grid& g = in.grid;
    const Stencil& st = in.stencil;
    const std::size_t cells = g.cells();
    const int n = st.size();
    const int ngrains = static_cast<int>(std::max<std::size_t>(in.orientation.size(), 1));
    auto grain_of = [&](std::ptrdiff_t c) { return in.grain ? (*in.grain)[c] : 0; };

    std::vector<Target> target(ngrains);
    for (int gr = 0; gr < ngrains; ++gr) target[gr] = grain_target(in, gr);

    // beta tables of the grain pairs that occur, and the points whose family
    // is complete and of one grain (uniform: one solve per grain).
    const auto points = g.points();
    std::unordered_map<std::uint64_t, std::vector<double>> beta;
    auto key = [&](int a, int b) { return static_cast<std::uint64_t>(std::min(a, b)) * ngrains + std::max(a, b); };
    std::vector<unsigned char> uniform(points.size(), 0);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const std::ptrdiff_t k = points[p];
      const int gk = grain_of(k);
      bool all = true;
      std::uint64_t last = ~std::uint64_t{0};
      for (int o = 0; o < n; ++o) {
        if (!in.in_family(k, o)) {
          all = false;
          continue;
        }
        const int gj = grain_of(k + st.lin[o]);
        all = all && gj == gk;
        const std::uint64_t kk = key(gk, gj);
        if (kk != last && !beta.count(kk)) beta.emplace(kk, pair_constants(in, std::min(gk, gj), std::max(gk, gj)));
        last = kk;
      }
      uniform[p] = all;
    }

    const double D = in.dilatation ? in.dilatation_constant : 0.0;
    std::vector<int> all_offsets(n);
    for (int o = 0; o < n; ++o) all_offsets[o] = o;
    std::vector<PointSolution> bulk(ngrains);
    std::vector<unsigned char> bulk_done(ngrains, 0);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const int gk = grain_of(points[p]);
      if (!uniform[p] || bulk_done[gk]) continue;
      const std::vector<double>& b = beta.at(key(gk, gk));
      FamilyMoments fm;
      for (int o = 0; o < n; ++o) fm.add(st, o, b[o]);
      bulk[gk] = moment::solve_point({fm, target[gk], D, st, all_offsets.data(), n});
      bulk_done[gk] = 1;
    }

    PointFactors f;
    PointWeights& wts = f.weights;
    if (in.dilatation) {
      wts.h[0].assign(cells, 1.0);
      wts.h[1].assign(cells, 0.0);
      wts.h[2].assign(cells, 0.0);
    }
    wts.g[0].assign(cells, 1.0);
    for (int i = 1; i < 5; ++i) wts.g[i].assign(cells, 0.0);
    // Each point writes its own cells, so the loop needs no lock; the
    // residuals are kept for the report (0 where a point did not fall back).
    f.fallback.assign(cells, 0);
    std::vector<double> residual(points.size(), 0.0);
    const long npoints = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (long p = 0; p < npoints; ++p) {
      const std::ptrdiff_t k = points[p];
      const int gk = grain_of(k);
      PointSolution sol;
      if (uniform[p]) {
        sol = bulk[gk];
      } else {
        FamilyMoments fm;
        std::vector<int> offsets;
        offsets.reserve(n);
        std::uint64_t last = ~std::uint64_t{0};
        const std::vector<double>* b = nullptr;
        for (int o = 0; o < n; ++o) {
          if (!in.in_family(k, o)) continue;
          const std::uint64_t kk = key(gk, grain_of(k + st.lin[o]));
          if (kk != last) b = &beta.at(kk);
          last = kk;
          fm.add(st, o, (*b)[o]);
          offsets.push_back(o);
        }
        sol = moment::solve_point({fm, target[gk], D, st, offsets.data(), static_cast<int>(offsets.size())});
      }
      if (in.dilatation) {
        for (int i = 0; i < 3; ++i) wts.h[i][k] = sol.h[i];
      }
      for (int i = 0; i < 5; ++i) wts.g[i][k] = sol.g[i];
      f.fallback[k] = sol.fallback;
      residual[p] = sol.residual;
    }
    for (std::size_t p = 0; p < points.size(); ++p) {
      const std::ptrdiff_t k = points[p];
      if (!f.fallback[k]) continue;
      ++f.fallback_points;
      if (residual[p] > f.worst_residual || f.worst_cell < 0) {
        f.worst_residual = residual[p];
        f.worst_cell = k;
      }
    }
    return f;
  }
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::SurfaceCorrection;
  d.name = "moment";
  d.description =
      "moment matching (the default): per-point angular weights that make every point's energy exact for every "
      "homogeneous strain, at any orientation and next to surfaces, cracks and grain boundaries (theory.md §5.2)";
  d.create = [](const PluginArgs&) { return std::make_unique<MomentCorrection>(); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
