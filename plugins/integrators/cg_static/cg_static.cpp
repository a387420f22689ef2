// cg_static: linear statics by matrix-free preconditioned conjugate
// gradients (theory.md §7).  The linearised PD operator K = -df/du (theory.md §3 with
// s = n.eta/|xi|, e = n, Lambda = 1) is symmetric positive definite, so
//   K_ff u_f = b_f + f_lin(u_p)|_f
// is solved by conjugate gradients (the algorithm of Eigen's
// ConjugateGradient) on a matrix-free operator that applies the bond
// kernels, with a Jacobi preconditioner from the exact stiffness diagonal.
// The vectors live on the lattice's cells, zero on the prescribed
// components, and every dot product is a global sum in the fixed block
// order (pdsim/model/global_sum.hpp): the iterates are the same bits on any
// thread or rank count.  Each iteration costs one linear force evaluation;
// the paper's ADR needs thousands.  Elastic scenes without damage only.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/interfaces/static_solver_keys.hpp"
#include "pdsim/model/model.hpp"

namespace pdsim {
namespace {

// A displacement-like vector over the cells: x and y components.
struct CellVector {
  std::vector<double> x, y;
  explicit CellVector(std::size_t cells) : x(cells, 0.0), y(cells, 0.0) {}
};

// The free components of the model's points, and the global dot products
// over them (the prescribed components of every vector stay zero).
class FreeDofs {
 public:
  explicit FreeDofs(const Model& m) : m_(m) {}
  bool free_x(std::ptrdiff_t c) const { return !(m_.constrained[c] & kConstrainX); }
  bool free_y(std::ptrdiff_t c) const { return !(m_.constrained[c] & kConstrainY); }
  double dot(const CellVector& a, const CellVector& b) const {
    return m_.sums.sum(m_.grid, m_.points, [&](std::ptrdiff_t c) { return a.x[c] * b.x[c] + a.y[c] * b.y[c]; });
  }
  // fn(c, x free, y free) for every point, in point order.
  template <class Fn>
  void each(Fn&& fn) const {
    for (auto c : m_.points) fn(c, free_x(c), free_y(c));
  }

 private:
  const Model& m_;
};

struct Interrupted {};

// q = K p through the PD kernels: q = -f_lin(p) on the free components.  One
// application per iteration: progress and interruption hook here.
class CgOperator {
 public:
  CgOperator(Model& m, const FreeDofs& dofs, IntegratorHost& host)
      : m_(m), dofs_(dofs), host_(host), fx_(m.grid.cells(), 0.0), fy_(m.grid.cells(), 0.0) {}

  void apply(const CellVector& p, CellVector& q, double residual, double tolerance) {
    // A non-finite search direction never recovers (CG would run on to
    // max_iterations): stop with the point and field (check_finite).
    bool finite = true;
    dofs_.each(
        [&](std::ptrdiff_t c, bool, bool) { finite = finite && std::isfinite(p.x[c]) && std::isfinite(p.y[c]); });
    if (!finite) {
      Fields& f = m_.fields;
      dofs_.each([&](std::ptrdiff_t c, bool fx, bool fy) {
        if (fx) f.ux[c] = p.x[c];
        if (fy) f.uy[c] = p.y[c];
      });
      host_.check_finite(applications_, 0.0);
    }
    m_.linear_force(p.x.data(), p.y.data(), fx_.data(), fy_.data());
    dofs_.each([&](std::ptrdiff_t c, bool fx, bool fy) {
      q.x[c] = fx ? -fx_[c] : 0.0;
      q.y[c] = fy ? -fy_[c] : 0.0;
    });
    ++applications_;
    if (!host_.iteration(applications_, residual, tolerance)) throw Interrupted();
  }

 private:
  Model& m_;
  const FreeDofs& dofs_;
  IntegratorHost& host_;
  std::vector<double> fx_, fy_;
  long applications_ = 0;
};

struct CgResult {
  long iterations = 0;
  double error = 0.0;  // |K u - b| / |b|
  bool converged = false;
  bool interrupted = false;
};

// Preconditioned CG from u = 0, as Eigen's conjugate_gradient: stops when
// |r|^2 < tol^2 |b|^2 or after max_iterations.
CgResult solve_cg(CgOperator& K, const FreeDofs& dofs, const CellVector& b, const CellVector& inv, double tol,
                  long max_it, CellVector& u) {
  CgResult out;
  const double rhs2 = dofs.dot(b, b);
  if (rhs2 == 0.0) {
    out.converged = true;
    return out;
  }
  const double threshold = std::max(tol * tol * rhs2, std::numeric_limits<double>::min());
  const std::size_t cells = b.x.size();
  CellVector r = b, z(cells), p(cells), q(cells);
  double r2 = dofs.dot(r, r);
  auto precondition = [&] {
    dofs.each([&](std::ptrdiff_t c, bool, bool) {
      z.x[c] = inv.x[c] * r.x[c];
      z.y[c] = inv.y[c] * r.y[c];
    });
  };
  long i = 0;
  if (r2 >= threshold) {
    precondition();
    p = z;
    double rz = dofs.dot(r, z);
    try {
      while (i < max_it) {
        K.apply(p, q, std::sqrt(r2 / rhs2), tol);
        const double alpha = rz / dofs.dot(p, q);
        dofs.each([&](std::ptrdiff_t c, bool, bool) {
          u.x[c] += alpha * p.x[c];
          u.y[c] += alpha * p.y[c];
          r.x[c] -= alpha * q.x[c];
          r.y[c] -= alpha * q.y[c];
        });
        r2 = dofs.dot(r, r);
        if (r2 < threshold) break;
        precondition();
        const double rz_old = rz;
        rz = dofs.dot(r, z);
        const double beta = rz / rz_old;
        dofs.each([&](std::ptrdiff_t c, bool, bool) {
          p.x[c] = z.x[c] + beta * p.x[c];
          p.y[c] = z.y[c] + beta * p.y[c];
        });
        ++i;
      }
    } catch (const Interrupted&) {
      out.interrupted = true;
    }
  }
  out.iterations = i;
  out.error = std::sqrt(r2 / rhs2);
  out.converged = !out.interrupted && out.error <= tol;
  return out;
}

class CgStatic final : public Integrator {
 public:
  explicit CgStatic(const PluginArgs& args) : params_(args.params) {}
  bool is_static() const override { return true; }
  bool is_linear() const override { return true; }
  bool supports_damage() const override { return false; }

  void run(IntegratorHost& host) override {
    Model& m = host.model();
    Fields& f = m.fields;
    const double tol = params_.real("tolerance");
    const long max_it = params_.integer("max_iterations");
    host.apply_boundary_conditions(0.0);
    const FreeDofs dofs(m);
    const std::size_t cells = m.grid.cells();

    // Right-hand side: applied body forces, minus the effect of prescribed
    // displacements (zero for clamps, but kept general).
    std::vector<double> px(cells, 0.0), py(cells, 0.0), gx(cells, 0.0), gy(cells, 0.0);
    bool prescribed = false;
    for (auto c : m.points) {
      if (m.constrained[c] & kConstrainX) prescribed |= (px[c] = f.ux[c]) != 0.0;
      if (m.constrained[c] & kConstrainY) prescribed |= (py[c] = f.uy[c]) != 0.0;
    }
    if (prescribed) m.linear_force(px.data(), py.data(), gx.data(), gy.data());
    CellVector b(cells);
    const bool body = !f.bx.empty();
    dofs.each([&](std::ptrdiff_t c, bool fx, bool fy) {
      if (fx) b.x[c] = (body ? f.bx[c] : 0.0) + (prescribed ? gx[c] : 0.0);
      if (fy) b.y[c] = (body ? f.by[c] : 0.0) + (prescribed ? gy[c] : 0.0);
    });

    std::vector<double> bound, dgx, dgy;
    m.stiffness_rows(bound, dgx, dgy);
    CellVector inv(cells);
    auto inverse = [&](double d, std::ptrdiff_t c) { return 1.0 / (d > 0.0 ? d : bound[c] > 0.0 ? bound[c] : 1.0); };
    dofs.each([&](std::ptrdiff_t c, bool fx, bool fy) {
      if (fx) inv.x[c] = inverse(dgx[c], c);
      if (fy) inv.y[c] = inverse(dgy[c], c);
    });

    CgOperator K(m, dofs, host);
    CellVector u(cells);
    const CgResult res = solve_cg(K, dofs, b, inv, tol, max_it, u);
    if (!res.interrupted) {
      dofs.each([&](std::ptrdiff_t c, bool fx, bool fy) {
        if (fx) f.ux[c] = u.x[c];
        if (fy) f.uy[c] = u.y[c];
      });
    }
    // Final nonlinear force, for the outputs and the finiteness check.
    m.internal_force(false);
    host.check_finite(res.iterations, 0.0);
    host.end_statics(res.iterations, res.converged, res.error);
  }

 private:
  Params params_;
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Integrator;
  d.name = "cg_static";
  d.description = "linear statics by matrix-free preconditioned conjugate gradients (theory.md §7), no damage";
  d.schema.real("tolerance")
      .with_unit("1")
      .positive()
      .below(1.0)
      .with_default(1e-8)
      .with_doc("converged when |K u - b| / |b| is below this");
  d.schema.integer("max_iterations").at_least(1).with_default(std::int64_t{20000}).with_doc("iteration limit");
  add_static_solver_keys(d.schema);
  d.create = [](const PluginArgs& a) { return std::make_unique<CgStatic>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
