// cg_static: linear statics by matrix-free preconditioned conjugate
// gradients (theory.md §7).  The linearised PD operator K = -df/du (theory.md §3 with
// s = n.eta/|xi|, e = n, Lambda = 1) is symmetric positive definite, so
//   K_ff u_f = b_f + f_lin(u_p)|_f
// is solved with Eigen's ConjugateGradient on a matrix-free operator that
// applies the bond kernels, with a Jacobi preconditioner from the exact
// stiffness diagonal.  Each iteration costs one linear force evaluation;
// the paper's ADR needs thousands.  Elastic scenes without damage only.
#include <cmath>
#include <stdexcept>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/integrator.hpp"
#include "pdsim/interfaces/static_solver_keys.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/util/eigen.hpp"

namespace pdsim {
namespace {

class CgOperator;

}  // namespace
}  // namespace pdsim

namespace Eigen::internal {
template <>
struct traits<pdsim::CgOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace pdsim {
namespace {

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

// The free components of the existing points, in point order.
struct DofMap {
  std::vector<std::ptrdiff_t> cell;
  std::vector<int> component;  // 0: x, 1: y
  explicit DofMap(const Model& m) {
    for (auto c : m.points) {
      if (!(m.constrained[c] & kConstrainX)) {
        cell.push_back(c);
        component.push_back(0);
      }
      if (!(m.constrained[c] & kConstrainY)) {
        cell.push_back(c);
        component.push_back(1);
      }
    }
  }
  Eigen::Index size() const { return static_cast<Eigen::Index>(cell.size()); }
};

// y = K x through the PD kernels: scatter x into the displacement arrays,
// evaluate the linear force, gather -f.
class CgOperator : public Eigen::EigenBase<CgOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  CgOperator(Model& m, const DofMap& dofs, IntegratorHost& host, long max_iterations)
      : m_(m),
        dofs_(dofs),
        host_(host),
        max_(max_iterations),
        ux_(m.grid.cells(), 0.0),
        uy_(m.grid.cells(), 0.0),
        fx_(m.grid.cells(), 0.0),
        fy_(m.grid.cells(), 0.0) {}

  Eigen::Index rows() const { return dofs_.size(); }
  Eigen::Index cols() const { return dofs_.size(); }

  template <typename Rhs>
  Eigen::Product<CgOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<CgOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  template <typename Dest, typename Src>
  void apply_add(Dest& dst, const Src& x, double alpha) const {
    // A non-finite search direction never recovers (CG would run on to
    // max_iterations): stop with the point and field (check_finite).
    if (!x.allFinite()) {
      Fields& f = m_.fields;
      for (Eigen::Index i = 0; i < dofs_.size(); ++i) (dofs_.component[i] ? f.uy : f.ux)[dofs_.cell[i]] = x(i);
      host_.check_finite(applications_, 0.0);
    }
    for (Eigen::Index i = 0; i < dofs_.size(); ++i) (dofs_.component[i] ? uy_ : ux_)[dofs_.cell[i]] = x(i);
    m_.linear_force(ux_.data(), uy_.data(), fx_.data(), fy_.data());
    for (Eigen::Index i = 0; i < dofs_.size(); ++i) {
      dst(i) -= alpha * (dofs_.component[i] ? fy_ : fx_)[dofs_.cell[i]];
    }
    // One application per iteration: progress and interruption hook here.
    ++applications_;
    if (!host_.iteration(applications_, residual_ ? *residual_ : std::nan(""), tolerance_)) throw Interrupted();
  }
  long applications() const { return applications_; }
  // The relative residual the preconditioner last saw, for the progress line.
  void report_residual(const double* residual, double tolerance) {
    residual_ = residual;
    tolerance_ = tolerance;
  }

 private:
  Model& m_;
  const DofMap& dofs_;
  IntegratorHost& host_;
  long max_;
  mutable std::vector<double> ux_, uy_, fx_, fy_;
  mutable long applications_ = 0;
  const double* residual_ = nullptr;
  double tolerance_ = 0.0;
};

// Jacobi preconditioner with the diagonal computed by the material kernels.
class JacobiPreconditioner {
 public:
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };
  JacobiPreconditioner() = default;
  void set_diagonal(Eigen::VectorXd inv) { inv_ = std::move(inv); }
  // Eigen's CG preconditions every new residual: its norm over |b| is the
  // relative residual it tests against the tolerance.
  void watch_residual(double rhs_norm) { rhs_norm_ = rhs_norm; }
  const double* residual() const { return &residual_; }
  template <typename MatType>
  JacobiPreconditioner& analyzePattern(const MatType&) {
    return *this;
  }
  template <typename MatType>
  JacobiPreconditioner& factorize(const MatType&) {
    return *this;
  }
  template <typename MatType>
  JacobiPreconditioner& compute(const MatType&) {
    return *this;
  }
  template <typename Rhs>
  Eigen::VectorXd solve(const Eigen::MatrixBase<Rhs>& b) const {
    if (rhs_norm_ > 0) residual_ = b.derived().norm() / rhs_norm_;
    return inv_.cwiseProduct(b.derived());
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  Eigen::VectorXd inv_;
  double rhs_norm_ = 0.0;
  mutable double residual_ = std::nan("");
};

}  // namespace
}  // namespace pdsim

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<pdsim::CgOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<pdsim::CgOperator, Rhs, generic_product_impl<pdsim::CgOperator, Rhs>> {
  using Scalar = typename Product<pdsim::CgOperator, Rhs>::Scalar;
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const pdsim::CgOperator& lhs, const Rhs& rhs, const Scalar& alpha) {
    lhs.apply_add(dst, rhs, alpha);
  }
};
}  // namespace Eigen::internal

namespace pdsim {
namespace {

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
    const DofMap dofs(m);

    // Right-hand side: applied body forces, minus the effect of prescribed
    // displacements (zero for clamps, but kept general).
    std::vector<double> px(m.grid.cells(), 0.0), py(m.grid.cells(), 0.0), gx(m.grid.cells()), gy(m.grid.cells());
    bool prescribed = false;
    for (auto c : m.points) {
      if (m.constrained[c] & kConstrainX) prescribed |= (px[c] = f.ux[c]) != 0.0;
      if (m.constrained[c] & kConstrainY) prescribed |= (py[c] = f.uy[c]) != 0.0;
    }
    if (prescribed) m.linear_force(px.data(), py.data(), gx.data(), gy.data());
    Eigen::VectorXd b(dofs.size());
    for (Eigen::Index i = 0; i < dofs.size(); ++i) {
      const auto c = dofs.cell[i];
      const bool y = dofs.component[i] != 0;
      const double body = f.bx.empty() ? 0.0 : (y ? f.by[c] : f.bx[c]);
      b(i) = body + (prescribed ? (y ? gy[c] : gx[c]) : 0.0);
    }

    std::vector<double> bound, dgx, dgy;
    m.stiffness_rows(bound, dgx, dgy);
    Eigen::VectorXd inv(dofs.size());
    for (Eigen::Index i = 0; i < dofs.size(); ++i) {
      const auto c = dofs.cell[i];
      double d = dofs.component[i] ? dgy[c] : dgx[c];
      if (!(d > 0.0)) d = bound[c] > 0.0 ? bound[c] : 1.0;
      inv(i) = 1.0 / d;
    }

    CgOperator K(m, dofs, host, max_it);
    Eigen::ConjugateGradient<CgOperator, Eigen::Lower | Eigen::Upper, JacobiPreconditioner> cg;
    K.report_residual(cg.preconditioner().residual(), tol);
    cg.setTolerance(tol);
    cg.setMaxIterations(max_it);
    cg.compute(K);
    cg.preconditioner().set_diagonal(inv);
    cg.preconditioner().watch_residual(b.norm());
    Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.size());
    bool interrupted = false;
    try {
      u = cg.solve(b);
    } catch (const Interrupted&) {
      interrupted = true;
    }
    if (!interrupted) {
      for (Eigen::Index i = 0; i < dofs.size(); ++i) (dofs.component[i] ? f.uy : f.ux)[dofs.cell[i]] = u(i);
    }
    // Final nonlinear force, for the outputs and the finiteness check.
    m.internal_force(false);
    host.check_finite(static_cast<long>(cg.iterations()), 0.0);
    host.end_statics(static_cast<long>(cg.iterations()), !interrupted && cg.info() == Eigen::Success, cg.error());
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
