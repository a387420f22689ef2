#include "fem_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>

#include <sys/mman.h>

#include "pdsim/core/errors.hpp"
#include "pdsim/util/eigen.hpp"

namespace pdsim::fem {

namespace {

// A pivot this small against the diagonal it came from is a rigid-body mode
// the boundary conditions leave free (or, equally fatal, roundoff of one).
constexpr double kSingularPivot = 1e-12;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The free unknowns of a list of nodes, in order.
std::vector<int> equations_of(const std::vector<int>& nodes, const std::vector<int>& eq) {
  std::vector<int> out;
  out.reserve(2 * nodes.size());
  for (int n : nodes) {
    for (int c = 0; c < 2; ++c) {
      const int e = eq[2 * static_cast<std::size_t>(n) + c];
      if (e >= 0) out.push_back(e);
    }
  }
  return out;
}

// The diagonal of K, for the pivot test.
std::vector<double> diagonal(const LinearSystem& sys) {
  const Mesh& mesh = *sys.mesh;
  const int ne = mesh.element().nodes(), nd = 2 * ne;
  std::vector<double> d(static_cast<std::size_t>(sys.equations), 0.0);
  int nodes[Element::kMaxNodes];
  for (int ej = 0; ej < mesh.elements_y(); ++ej) {
    for (int ei = 0; ei < mesh.elements_x(); ++ei) {
      if (!mesh.element_exists(ei, ej)) continue;
      const std::vector<double>& K = sys.element(ei, ej);
      mesh.element_nodes(ei, ej, nodes);
      for (int r = 0; r < nd; ++r) {
        const int e = (*sys.eq)[2 * static_cast<std::size_t>(nodes[r / 2]) + r % 2];
        if (e >= 0) d[e] += K[static_cast<std::size_t>(r) * nd + r];
      }
    }
  }
  return d;
}

struct Front {
  int first = 0, count = 0;   // own equations [first, first + count)
  std::vector<int> boundary;  // outline equations, ascending
  std::size_t factor = 0;     // offset of L11 (count^2) then L21 (boundary x count) in the factor arena
  int rows() const { return count + static_cast<int>(boundary.size()); }
};

using Map = Eigen::Map<Eigen::MatrixXd>;

// Uninitialised doubles for the factor and the fronts, on transparent huge
// pages where the kernel offers them: on this kind of (virtual) machine a
// page fault per 4 KiB costs about as much as the factorisation itself.
class Arena {
 public:
  explicit Arena(std::size_t n) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t bytes = std::max<std::size_t>(1, (n * sizeof(double) + kHuge - 1) / kHuge) * kHuge;
    data_.reset(static_cast<double*>(std::aligned_alloc(kHuge, bytes)));
    if (!data_) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    (void)madvise(data_.get(), bytes, MADV_HUGEPAGE);  // only a hint
#endif
  }
  double* data() {
    return data_.get();
  }

 private:
  struct Free {
    void operator()(double* p) const { std::free(p); }
  };
  std::unique_ptr<double, Free> data_;
};

}  // namespace

void throw_singular() {
  throw InputError(
      "the FEM reference cannot solve this scene: its fixed boundaries do not prevent rigid-body motion (the "
      "stiffness matrix is singular); fix both components somewhere, or x on one edge and y on another");
}

std::vector<double> solve_multifrontal(const LinearSystem& sys, const std::vector<double>& rhs, SolveFacts& facts) {
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh& mesh = *sys.mesh;
  const std::vector<DissectionBox>& boxes = *sys.boxes;
  const std::vector<int>& eq = *sys.eq;
  const int ne = mesh.element().nodes(), nd = 2 * ne;
  const std::vector<double> kdiag = diagonal(sys);

  // Sizes first, so that three arenas hold everything: the factor, one front
  // at a time, and the update matrices, which live on a stack (children are
  // finished just before their parent).  Fresh memory for every front costs
  // more in page faults than the arithmetic.
  std::vector<Front> fronts(boxes.size());
  std::size_t factor_size = 0, front_size = 0, stack_size = 0, stack_peak = 0;
  int next = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    Front& f = fronts[b];
    const std::vector<int> own = equations_of(boxes[b].own, eq);
    f.first = next;
    f.count = static_cast<int>(own.size());
    for (std::size_t k = 0; k < own.size(); ++k) {
      if (own[k] != next + static_cast<int>(k)) throw std::logic_error("fem: equations not numbered by box");
    }
    next += f.count;
    f.boundary = equations_of(boxes[b].boundary, eq);
    std::sort(f.boundary.begin(), f.boundary.end());
    const std::size_t no = static_cast<std::size_t>(f.count), nb = f.boundary.size(), m = no + nb;
    f.factor = factor_size;
    factor_size += no * m;
    front_size = std::max(front_size, m * m);
    if (!boxes[b].leaf()) {
      for (int child : boxes[b].child) stack_size -= fronts[child].boundary.size() * fronts[child].boundary.size();
    }
    stack_size += nb * nb;
    stack_peak = std::max(stack_peak, stack_size);
  }
  if (next != sys.equations) throw std::logic_error("fem: the boxes miss equations");
  Arena factor(factor_size), front(front_size), stack(stack_peak);
  std::vector<std::size_t> update_at(boxes.size(), 0);  // offset of a box's update matrix on the stack
  std::size_t top = 0;

  std::vector<int> local(static_cast<std::size_t>(sys.equations), -1);  // equation -> row of the current front
  int nodes[Element::kMaxNodes];
  int rows[2 * Element::kMaxNodes];
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const DissectionBox& box = boxes[b];
    const Front& f = fronts[b];
    const int no = f.count, nb = static_cast<int>(f.boundary.size()), m = no + nb;
    for (int k = 0; k < no; ++k) local[f.first + k] = k;
    for (int k = 0; k < nb; ++k) local[f.boundary[k]] = no + k;

    // Gather the front (lower triangle).
    Map F(front.data(), m, m);
    F.setZero();
    auto add = [&](int r, int c, double v) {
      if (r >= c)
        F(r, c) += v;
      else
        F(c, r) += v;
    };
    if (box.leaf()) {
      for (int ej = box.f0; ej < box.f1; ++ej) {
        for (int ei = box.e0; ei < box.e1; ++ei) {
          if (!mesh.element_exists(ei, ej)) continue;
          const std::vector<double>& K = sys.element(ei, ej);
          mesh.element_nodes(ei, ej, nodes);
          for (int r = 0; r < nd; ++r) {
            const int e = eq[2 * static_cast<std::size_t>(nodes[r / 2]) + r % 2];
            rows[r] = e >= 0 ? local[e] : -1;
            if (e >= 0 && rows[r] < 0) throw std::logic_error("fem: an element reaches outside its box");
          }
          for (int r = 0; r < nd; ++r) {
            if (rows[r] < 0) continue;
            for (int c = 0; c <= r; ++c) {
              if (rows[c] >= 0) add(rows[r], rows[c], K[static_cast<std::size_t>(r) * nd + c]);
            }
          }
        }
      }
    } else {
      for (int child : box.child) {
        const std::vector<int>& cb = fronts[child].boundary;
        const int n = static_cast<int>(cb.size());
        const Map U(stack.data() + update_at[child], n, n);
        for (int c = 0; c < n; ++c) {
          const int lc = local[cb[c]];
          if (lc < 0) throw std::logic_error("fem: a child's outline is not in its parent's front");
          for (int r = c; r < n; ++r) add(local[cb[r]], lc, U(r, c));
        }
      }
      // The second child's update is on top of the first's.
      top = update_at[box.child[0]];
    }
    for (int k = 0; k < no; ++k) local[f.first + k] = -1;
    for (int k = 0; k < nb; ++k) local[f.boundary[k]] = -1;

    // Eliminate the own unknowns: L11 L11^T = F11, L21 = F21 L11^-T, and
    // the update F22 - L21 L21^T for the parent.
    Map L11(factor.data() + f.factor, no, no),
        L21(factor.data() + f.factor + static_cast<std::size_t>(no) * no, nb, no);
    L11 = F.topLeftCorner(no, no);
    if (no > 0) {
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L11);
      if (llt.info() != Eigen::Success) throw_singular();
      for (int k = 0; k < no; ++k) {
        if (!(L11(k, k) * L11(k, k) > kSingularPivot * kdiag[f.first + k])) throw_singular();
      }
    }
    L21 = F.bottomLeftCorner(nb, no);
    if (no > 0 && nb > 0) L11.transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(L21);
    update_at[b] = top;
    if (nb > 0) {
      Map U(stack.data() + top, nb, nb);
      U = F.bottomRightCorner(nb, nb);
      if (no > 0) U.selfadjointView<Eigen::Lower>().rankUpdate(L21, -1.0);
      top += static_cast<std::size_t>(nb) * nb;
    }
    facts.factor_entries += 0.5 * no * (no + 1) + static_cast<double>(no) * nb;
  }

  // L y = rhs, then L^T x = y.
  std::vector<double> x = rhs;
  Eigen::VectorXd xb;
  for (const Front& f : fronts) {
    const int no = f.count, nb = static_cast<int>(f.boundary.size());
    if (no == 0) continue;
    const Map L11(factor.data() + f.factor, no, no),
        L21(factor.data() + f.factor + static_cast<std::size_t>(no) * no, nb, no);
    Eigen::Map<Eigen::VectorXd> xo(x.data() + f.first, no);
    L11.triangularView<Eigen::Lower>().solveInPlace(xo);
    if (nb == 0) continue;
    xb.noalias() = L21 * xo;
    for (int k = 0; k < nb; ++k) x[f.boundary[k]] -= xb[k];
  }
  for (auto it = fronts.rbegin(); it != fronts.rend(); ++it) {
    const Front& f = *it;
    const int no = f.count, nb = static_cast<int>(f.boundary.size());
    if (no == 0) continue;
    const Map L11(factor.data() + f.factor, no, no),
        L21(factor.data() + f.factor + static_cast<std::size_t>(no) * no, nb, no);
    Eigen::Map<Eigen::VectorXd> xo(x.data() + f.first, no);
    if (nb > 0) {
      xb.resize(nb);
      for (int k = 0; k < nb; ++k) xb[k] = x[f.boundary[k]];
      xo.noalias() -= L21.transpose() * xb;
    }
    L11.transpose().triangularView<Eigen::Upper>().solveInPlace(xo);
  }
  facts.factor_seconds = seconds_since(t0);
  return x;
}

std::vector<double> solve_simplicial(const LinearSystem& sys, const std::vector<double>& rhs, SolveFacts& facts) {
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh& mesh = *sys.mesh;
  const std::vector<int>& eq = *sys.eq;
  const int ne = mesh.element().nodes(), nd = 2 * ne;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(mesh.element_count() * static_cast<std::size_t>(nd) * (nd + 1) / 2);
  int nodes[Element::kMaxNodes];
  int rows[2 * Element::kMaxNodes];
  for (int ej = 0; ej < mesh.elements_y(); ++ej) {
    for (int ei = 0; ei < mesh.elements_x(); ++ei) {
      if (!mesh.element_exists(ei, ej)) continue;
      const std::vector<double>& K = sys.element(ei, ej);
      mesh.element_nodes(ei, ej, nodes);
      for (int r = 0; r < nd; ++r) rows[r] = eq[2 * static_cast<std::size_t>(nodes[r / 2]) + r % 2];
      for (int r = 0; r < nd; ++r) {
        for (int c = 0; c < nd; ++c) {
          // Free, and in the upper triangle (row <= column).
          if (rows[r] >= 0 && rows[c] >= rows[r])
            triplets.emplace_back(rows[r], rows[c], K[static_cast<std::size_t>(r) * nd + c]);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> A(sys.equations, sys.equations);
  A.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>>().swap(triplets);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper> ldlt;
  ldlt.compute(A);
  if (ldlt.info() != Eigen::Success) throw_singular();
  const Eigen::VectorXd D = ldlt.vectorD();
  const Eigen::VectorXd diag = A.diagonal();
  // D is in the solver's permuted order: compare with the largest diagonal.
  if (!(D.minCoeff() > kSingularPivot * diag.maxCoeff())) throw_singular();
  const Eigen::VectorXd x = ldlt.solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), sys.equations));
  facts.factor_entries = static_cast<double>(ldlt.matrixL().nestedExpression().nonZeros());
  facts.factor_seconds = seconds_since(t0);
  return {x.data(), x.data() + x.size()};
}

}  // namespace pdsim::fem
