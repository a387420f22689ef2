// adr: adaptive dynamic relaxation for statics (Kilic & Madenci 2010, theory.md §7).
//   fictitious density  lambda_k = 1/4 dt^2 sum_j |K_kj|   (Gershgorin rows, dt = 1)
//   v(n+1/2) = ((2 - c dt) v(n-1/2) + 2 dt F(n) / lambda) / (2 + c dt)
//   u(n+1)   = u(n) + dt v(n+1/2)
//   c(n)     = 2 sqrt(u^T K_local u / u^T u),  K_local = -(F(n) - F(n-1)) / (lambda dt v(n-1/2)),
//              clamped to [0, 2)
// Converged when |F| over the free components, relative to the applied load
// |b|, falls below the tolerance (paper: 1e-8).
#include <algorithm>
#include <array>
#include <cmath>
#include <istream>
#include <ostream>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/interfaces/static_solver_keys.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

class Adr final : public Integrator {
 public:
  explicit Adr(const PluginArgs& args) : params_(args.params) {}
  bool is_static() const override { return true; }
  bool supports_damage() const override { return false; }

  void run(IntegratorHost& host) override {
    Model& m = host.model();
    Fields& f = m.fields;
    const double tol = params_.real("tolerance");
    const long max_it = params_.integer("max_iterations");
    const std::size_t cells = m.grid.cells();

    std::vector<double> bound, dgx, dgy;
    m.stiffness_rows(bound, dgx, dgy);
    std::vector<double> lambda(cells, 0.0);
    for (auto c : m.points) lambda[c] = 0.25 * std::max(bound[c], 1e-300);

    host.apply_boundary_conditions(0.0);
    const bool body = !f.bx.empty();
    // Sums in the global block order (global_sum.hpp): the same on any rank count.
    const double load2 = !body ? 0.0 : m.sums.sum(m.grid, m.points, [&](std::ptrdiff_t c) {
      return (m.constrained[c] & kConstrainX ? 0.0 : f.bx[c] * f.bx[c]) +
             (m.constrained[c] & kConstrainY ? 0.0 : f.by[c] * f.by[c]);
    });
    std::vector<double> vx(cells, 0.0), vy(cells, 0.0), Fx(cells, 0.0), Fy(cells, 0.0), Gx(cells), Gy(cells);
    auto residual_forces = [&](std::vector<double>& rx, std::vector<double>& ry) {
      m.internal_force(false);
      return m.sums.sum(m.grid, m.points, [&](std::ptrdiff_t c) {
        const unsigned char fixed = m.constrained[c];
        rx[c] = (fixed & kConstrainX) ? 0.0 : f.fx[c] + (body ? f.bx[c] : 0.0);
        ry[c] = (fixed & kConstrainY) ? 0.0 : f.fy[c] + (body ? f.by[c] : 0.0);
        return rx[c] * rx[c] + ry[c] * ry[c];
      });
    };
    // Without an applied load the residual is measured against the
    // reactions of the first evaluation (prescribed displacements).
    // A non-finite residual means a non-finite field (check_finite names the
    // point and field), or sums of squares that overflow: never iterate on.
    auto check_residual = [&](long iteration, double value) {
      if (std::isfinite(value)) return;
      host.check_finite(iteration, 0.0);
      throw NumericalError("numerical failure at iteration " + std::to_string(iteration) +
                           " of the static solver: the residual force norm is " + format_sig(value) +
                           " (the loads or stiffnesses overflow double precision)");
    };
    double r2 = residual_forces(Fx, Fy);
    check_residual(0, load2);
    check_residual(0, r2);
    const double scale = load2 > 0.0 ? std::sqrt(load2) : std::max(std::sqrt(r2), 1e-300);
    double residual = std::sqrt(r2) / scale;
    long it = 0;
    bool converged = residual < tol;
    while (!converged && it < max_it) {
      // Damping from the local stiffness along the last step.
      double c = 0.0;
      if (it > 0) {
        const auto nd = m.sums.over<2>(m.grid, m.points, [&](std::ptrdiff_t p, std::array<double, 2>& t) {
          const auto upd = [&](double u, double F, double G, double v, double lam) {
            if (v != 0.0) t[0] += u * u * (-(F - G) / (lam * v));
            t[1] += u * u;
          };
          upd(f.ux[p], Fx[p], Gx[p], vx[p], lambda[p]);
          upd(f.uy[p], Fy[p], Gy[p], vy[p], lambda[p]);
        });
        const double num = nd[0], den = nd[1];
        c = (den > 0.0 && num > 0.0) ? std::min(2.0 * std::sqrt(num / den), 1.999) : 0.0;
      }
      for (auto p : m.points) {
        const unsigned char fixed = m.constrained[p];
        if (it == 0) {
          vx[p] = 0.5 * Fx[p] / lambda[p];
          vy[p] = 0.5 * Fy[p] / lambda[p];
        } else {
          vx[p] = ((2.0 - c) * vx[p] + 2.0 * Fx[p] / lambda[p]) / (2.0 + c);
          vy[p] = ((2.0 - c) * vy[p] + 2.0 * Fy[p] / lambda[p]) / (2.0 + c);
        }
        if (!(fixed & kConstrainX)) f.ux[p] += vx[p];
        if (!(fixed & kConstrainY)) f.uy[p] += vy[p];
      }
      std::swap(Fx, Gx);
      std::swap(Fy, Gy);
      r2 = residual_forces(Fx, Fy);
      residual = std::sqrt(r2) / scale;
      ++it;
      check_residual(it, residual);
      converged = residual < tol;
      if (!host.iteration(it, residual, tol)) break;
    }
    host.end_statics(it, converged, residual);
  }

 private:
  Params params_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Integrator;
  d.name = "adr";
  d.description = "static solution by adaptive dynamic relaxation (Kilic & Madenci 2010, theory.md §7)";
  d.schema.real("tolerance")
      .with_unit("1")
      .positive()
      .below(1.0)
      .with_default(1e-8)
      .with_doc("converged when |residual force| / |applied load| is below this");
  d.schema.integer("max_iterations").at_least(1).with_default(std::int64_t{200000}).with_doc("iteration limit");
  add_static_solver_keys(d.schema);
  d.create = [](const PluginArgs& a) { return std::make_unique<Adr>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
