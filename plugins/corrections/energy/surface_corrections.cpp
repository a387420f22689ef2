// Surface corrections (theory.md §5, paper appendix B).
//
// energy: for the loadings u = zeta x_alpha e_alpha (alpha = x, y) every
// point gets, per part of the energy, the ratio of the reference value to
// its own discrete value:
//   D_alpha  = zeta / theta_k,  theta_k = d delta sum_j w s Lambda
//   S_alpha  = W_ref / W_k,     W_k = delta sum_j w g(psi) (|y| - |xi|)^2 / |xi|
// with g the term's directional weight (1, or sin^2 psi cos^2 psi for the
// cubic part).  The loadings are evaluated in the small-strain limit, where
// s = zeta n_alpha^2 and Lambda = 1 exactly and zeta cancels; with a finite
// zeta the exact stretch would bias every factor by O(zeta).  The reference
// is the continuum integral over the disc (pi h delta^4 zeta^2 / 4 for the
// isotropic part, (38 pi k1 + 5 pi k3) h delta^4 zeta^2 / 192 for the cubic
// part), computed here by quadrature of the same integrand (over the radius
// too when the term's weight depends on the bond length, as a conical
// micromodulus does: the material's own bond energy), or the complete
// bulk family for terms that live on lattice directions.  Interior points
// therefore get factors slightly different from 1, which corrects the
// lattice's quadrature error as well.
//
// none: every factor is 1.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "pdsim/interfaces/corrections.hpp"
#include "pdsim/materials/radial_quadrature.hpp"

namespace pdsim {
namespace {

// delta * h * integral_0^delta integral_0^2pi g(phi - gamma, xi) xi^2 n_alpha^4 dphi dxi;
// for a g independent of xi the radial integral is delta^3 / 3.  The
// trapezoidal rule is exact for trigonometric polynomials of degree below
// its point count, so 720 points give the angular integral to rounding.
double continuum_reference(const EnergyTerm& term, double gamma, int alpha, double delta, double h) {
  constexpr int kPoints = 720;
  const auto angular = [&](double r) {
    double sum = 0.0;
    for (int i = 0; i < kPoints; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / kPoints;
      const double n = alpha == 0 ? std::cos(phi) : std::sin(phi);
      sum += term.weight(phi - gamma, r) * n * n * n * n;
    }
    return sum * 2.0 * std::numbers::pi / kPoints;
  };
  if (!term.length_dependent) return delta * h * std::pow(delta, 3) / 3.0 * angular(delta);
  return delta * h * radial_integral(delta, [&](double r) { return r * r * angular(r); });
}

double bulk_reference(const EnergyTerm& term, double gamma, int alpha, const Stencil& st, double delta) {
  double sum = 0.0;
  for (int o = 0; o < st.size(); ++o) {
    const double n = alpha == 0 ? st.nx[o] : st.ny[o];
    sum += st.weight[o] * term.weight(st.phi[o] - gamma, st.length[o]) * st.length[o] * n * n * n * n;
  }
  return delta * sum;
}

class EnergyCorrection final : public SurfaceCorrection {
 public:
  PointFactors compute(const CorrectionInput& in) const override {
    const Grid& g = in.grid;
    const Stencil& st = in.stencil;
    const std::size_t cells = g.cells();
    const std::size_t nterms = in.terms.size();
    const std::size_t ngrains = in.orientation.size();
    // Reference energies per grain, term and loading direction.
    std::vector<double> ref(ngrains * nterms * 2);
    for (std::size_t gr = 0; gr < ngrains; ++gr) {
      for (std::size_t t = 0; t < nterms; ++t) {
        for (int a = 0; a < 2; ++a) {
          ref[(gr * nterms + t) * 2 + a] =
              in.terms[t].continuum_reference
                  ? continuum_reference(in.terms[t], in.orientation[gr], a, in.horizon, in.thickness)
                  : bulk_reference(in.terms[t], in.orientation[gr], a, st, in.horizon);
        }
      }
    }
    // Per-grain directional weights of every offset, so the point loop below
    // does no trigonometry.
    std::vector<double> weight(ngrains * nterms * st.size());
    for (std::size_t gr = 0; gr < ngrains; ++gr) {
      for (std::size_t t = 0; t < nterms; ++t) {
        for (int o = 0; o < st.size(); ++o) {
          weight[(gr * nterms + t) * st.size() + o] = in.terms[t].weight(st.phi[o] - in.orientation[gr], st.length[o]);
        }
      }
    }

    PointFactors f;
    for (int a = 0; a < 2; ++a) {
      if (in.dilatation) f.dilatation[a].assign(cells, 1.0);
      f.terms[a].assign(nterms, std::vector<double>(cells, 1.0));
    }
    const auto points = g.points();
    const long npoints = static_cast<long>(points.size());
#pragma omp parallel
    {
      std::vector<double> W[2] = {std::vector<double>(nterms), std::vector<double>(nterms)};
#pragma omp for schedule(static)
      for (long p = 0; p < npoints; ++p) {
        const std::ptrdiff_t k = points[p];
        const std::size_t gr = in.grain ? static_cast<std::size_t>((*in.grain)[k]) : 0;
        double theta[2] = {0, 0};
        for (auto& v : W) std::fill(v.begin(), v.end(), 0.0);
        for (int o = 0; o < st.size(); ++o) {
          if (!in.exists(k, o)) continue;
          const double nx2 = st.nx[o] * st.nx[o], ny2 = st.ny[o] * st.ny[o];
          const double w = st.weight[o];
          theta[0] += w * nx2;  // s Lambda = zeta n_x^2 per unit zeta
          theta[1] += w * ny2;
          for (std::size_t t = 0; t < nterms; ++t) {
            const double wl = w * weight[(gr * nterms + t) * st.size() + o] * st.length[o];
            W[0][t] += wl * nx2 * nx2;  // (|y| - |xi|)^2 / |xi| = zeta^2 |xi| n^4
            W[1][t] += wl * ny2 * ny2;
          }
        }
        for (int a = 0; a < 2; ++a) {
          if (in.dilatation && theta[a] > 0.0) f.dilatation[a][k] = 1.0 / (in.dilatation_constant * theta[a]);
          for (std::size_t t = 0; t < nterms; ++t) {
            const double disc = in.horizon * W[a][t];
            const double r = ref[(gr * nterms + t) * 2 + a];
            // A point with no bond of this term keeps factor 1 (nothing to scale).
            if (disc > 0.0 && r > 0.0) f.terms[a][t][k] = r / disc;
          }
        }
      }
    }
    return f;
  }
};

class NoSurfaceCorrection final : public SurfaceCorrection {
 public:
  PointFactors compute(const CorrectionInput&) const override { return {}; }
};

void register_plugins(Registrar& r) {
  PluginDescriptor e;
  e.kind = PluginKind::SurfaceCorrection;
  e.name = "energy";
  e.description =
      "energy method: per-point dilatation and bond factors from uniaxial x and y loadings (theory.md §5.1)";
  e.create = [](const PluginArgs&) { return std::make_unique<EnergyCorrection>(); };
  r.add(std::move(e));
  PluginDescriptor n;
  n.kind = PluginKind::SurfaceCorrection;
  n.name = "none";
  n.description = "no surface correction: points near surfaces are softer than the continuum";
  n.create = [](const PluginArgs&) { return std::make_unique<NoSurfaceCorrection>(); };
  r.add(std::move(n));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
