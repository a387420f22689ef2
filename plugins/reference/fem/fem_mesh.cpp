#include "fem_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdsim::fem {

Element::Element(ElementType type) : type_(type), order_(type == ElementType::Q4 ? 1 : 2) {
  for (int lj = 0; lj <= order_; ++lj) {
    for (int li = 0; li <= order_; ++li) {
      if (type == ElementType::Q8 && li == 1 && lj == 1) continue;  // serendipity: no centre node
      li_.push_back(li);
      lj_.push_back(lj);
    }
  }
}

namespace {

// 1D Lagrange polynomials through -1, 0, 1 (quadratic) or -1, 1 (linear),
// node k of the 1D lattice, and their derivatives.
double lagrange(int order, int k, double s) {
  if (order == 1) return k == 0 ? 0.5 * (1.0 - s) : 0.5 * (1.0 + s);
  if (k == 0) return 0.5 * s * (s - 1.0);
  if (k == 1) return 1.0 - s * s;
  return 0.5 * s * (s + 1.0);
}

double lagrange_derivative(int order, int k, double s) {
  if (order == 1) return k == 0 ? -0.5 : 0.5;
  if (k == 0) return s - 0.5;
  if (k == 1) return -2.0 * s;
  return s + 0.5;
}

}  // namespace

void Element::shape(double xi, double eta, double* N, double* dxi, double* deta) const {
  const int n = nodes();
  for (int a = 0; a < n; ++a) {
    if (type_ != ElementType::Q8) {
      // Tensor-product Lagrange (Q4, Q9).
      const double fx = lagrange(order_, li_[a], xi), fy = lagrange(order_, lj_[a], eta);
      N[a] = fx * fy;
      if (dxi) dxi[a] = lagrange_derivative(order_, li_[a], xi) * fy;
      if (deta) deta[a] = fx * lagrange_derivative(order_, lj_[a], eta);
      continue;
    }
    // Q8 serendipity, node at (xa, ya) in {-1, 0, 1}^2 without the centre.
    const double xa = li_[a] - 1.0, ya = lj_[a] - 1.0;
    if (xa != 0.0 && ya != 0.0) {
      const double px = 1.0 + xa * xi, py = 1.0 + ya * eta, q = xa * xi + ya * eta - 1.0;
      N[a] = 0.25 * px * py * q;
      if (dxi) dxi[a] = 0.25 * xa * py * (q + px);
      if (deta) deta[a] = 0.25 * ya * px * (q + py);
    } else if (xa == 0.0) {
      const double py = 1.0 + ya * eta;
      N[a] = 0.5 * (1.0 - xi * xi) * py;
      if (dxi) dxi[a] = -xi * py;
      if (deta) deta[a] = 0.5 * (1.0 - xi * xi) * ya;
    } else {
      const double px = 1.0 + xa * xi;
      N[a] = 0.5 * px * (1.0 - eta * eta);
      if (dxi) dxi[a] = 0.5 * xa * (1.0 - eta * eta);
      if (deta) deta[a] = -px * eta;
    }
  }
}

void gauss_rule(int n, double* x, double* w) {
  if (n == 1) {
    x[0] = 0.0;
    w[0] = 2.0;
  } else if (n == 2) {
    x[0] = -1.0 / std::sqrt(3.0);
    x[1] = -x[0];
    w[0] = w[1] = 1.0;
  } else {
    x[0] = -std::sqrt(0.6);
    x[1] = 0.0;
    x[2] = -x[0];
    w[0] = w[2] = 5.0 / 9.0;
    w[1] = 8.0 / 9.0;
  }
}

Mesh::Mesh(const Grid& grid, ElementType type, int refine)
    : grid_(grid), element_(type), refine_(refine), h_(grid.dx() / refine) {
  const int p = element_.order();
  corner_ = {grid.origin().x - 0.5 * grid.dx(), grid.origin().y - 0.5 * grid.dx()};
  ex_ = grid.nx() * refine;
  ey_ = grid.ny() * refine;
  nx_nodes_ = ex_ * p + 1;
  ny_nodes_ = ey_ * p + 1;
  node_id_.assign(static_cast<std::size_t>(nx_nodes_) * ny_nodes_, -1);
  // Number the nodes row by row of the node lattice (a banded order; the
  // solver reorders anyway).
  std::vector<unsigned char> used(node_id_.size(), 0);
  for (int ej = 0; ej < ey_; ++ej) {
    for (int ei = 0; ei < ex_; ++ei) {
      if (!element_exists(ei, ej)) continue;
      ++element_count_;
      for (int a = 0; a < element_.nodes(); ++a) {
        used[static_cast<std::size_t>(ej * p + element_.lj(a)) * nx_nodes_ + ei * p + element_.li(a)] = 1;
      }
    }
  }
  const double hn = h_ / p;
  for (int J = 0; J < ny_nodes_; ++J) {
    for (int I = 0; I < nx_nodes_; ++I) {
      const std::size_t at = static_cast<std::size_t>(J) * nx_nodes_ + I;
      if (!used[at]) continue;
      node_id_[at] = static_cast<int>(positions_.size());
      positions_.push_back({corner_.x + I * hn, corner_.y + J * hn});
    }
  }
}

void Mesh::element_nodes(int ei, int ej, int* out) const {
  const int p = element_.order();
  for (int a = 0; a < element_.nodes(); ++a) out[a] = node_at(ei * p + element_.li(a), ej * p + element_.lj(a));
}

bool Mesh::locate(Vec2 p, int& ei, int& ej, double& xi, double& eta) const {
  const double fx = (p.x - corner_.x) / h_, fy = (p.y - corner_.y) / h_;
  if (!std::isfinite(fx) || !std::isfinite(fy)) return false;
  // A point on an element edge (within rounding) belongs to the elements on
  // both sides; try the one below, then the one above.
  constexpr double kEdge = 1e-9;
  const int i_lo = static_cast<int>(std::floor(fx - kEdge)), i_hi = static_cast<int>(std::floor(fx + kEdge));
  const int j_lo = static_cast<int>(std::floor(fy - kEdge)), j_hi = static_cast<int>(std::floor(fy + kEdge));
  for (int j = j_lo; j <= j_hi; ++j) {
    for (int i = i_lo; i <= i_hi; ++i) {
      if (!element_exists(i, j)) continue;
      ei = i;
      ej = j;
      xi = std::clamp(2.0 * (fx - i) - 1.0, -1.0, 1.0);
      eta = std::clamp(2.0 * (fy - j) - 1.0, -1.0, 1.0);
      return true;
    }
  }
  return false;
}

namespace {

class NestedDissection {
 public:
  explicit NestedDissection(const Mesh& mesh) : mesh_(mesh), p_(mesh.order()) {}

  std::vector<DissectionBox> run() {
    split(0, mesh_.elements_x(), 0, mesh_.elements_y());
    return std::move(boxes_);
  }

 private:
  static constexpr int kLeaf = 2;  // elements per side of the smallest boxes

  // Node-lattice range owned along one direction by the element range [a, b).
  static void owned(int a, int b, int count, int p, int& lo, int& hi) {
    lo = a == 0 ? 0 : a * p + 1;
    hi = b == count ? b * p : b * p - 1;
  }

  void take(std::vector<int>& out, int I0, int I1, int J0, int J1) const {
    for (int J = J0; J <= J1; ++J) {
      for (int I = I0; I <= I1; ++I) {
        const int n = mesh_.node_at(I, J);
        if (n >= 0) out.push_back(n);
      }
    }
  }

  int split(int e0, int e1, int f0, int f1) {
    DissectionBox box;
    box.e0 = e0;
    box.e1 = e1;
    box.f0 = f0;
    box.f1 = f1;
    int I0, I1, J0, J1;
    owned(e0, e1, mesh_.elements_x(), p_, I0, I1);
    owned(f0, f1, mesh_.elements_y(), p_, J0, J1);
    if (e1 - e0 <= kLeaf && f1 - f0 <= kLeaf) {
      take(box.own, I0, I1, J0, J1);
    } else if (e1 - e0 >= f1 - f0) {
      const int m = (e0 + e1) / 2;
      box.child[0] = split(e0, m, f0, f1);
      box.child[1] = split(m, e1, f0, f1);
      take(box.own, m * p_, m * p_, J0, J1);
    } else {
      const int m = (f0 + f1) / 2;
      box.child[0] = split(e0, e1, f0, m);
      box.child[1] = split(e0, e1, m, f1);
      take(box.own, I0, I1, m * p_, m * p_);
    }
    // The outline's nodes that the box does not own.
    auto outline = [&](int I, int J) {
      const bool mine = I >= I0 && I <= I1 && J >= J0 && J <= J1;
      const int n = mesh_.node_at(I, J);
      if (!mine && n >= 0) box.boundary.push_back(n);
    };
    for (int I = e0 * p_; I <= e1 * p_; ++I) {
      outline(I, f0 * p_);
      outline(I, f1 * p_);
    }
    for (int J = f0 * p_ + 1; J < f1 * p_; ++J) {
      outline(e0 * p_, J);
      outline(e1 * p_, J);
    }
    boxes_.push_back(std::move(box));
    return static_cast<int>(boxes_.size()) - 1;
  }

  const Mesh& mesh_;
  int p_;
  std::vector<DissectionBox> boxes_;
};

}  // namespace

std::vector<DissectionBox> nested_dissection(const Mesh& mesh) {
  return NestedDissection(mesh).run();
}

Vec2 evaluate(const Mesh& mesh, const std::vector<double>& u, Vec2 p) {
  int ei = 0, ej = 0;
  double xi = 0.0, eta = 0.0;
  if (!mesh.locate(p, ei, ej, xi, eta)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const Element& el = mesh.element();
  double N[Element::kMaxNodes];
  int nodes[Element::kMaxNodes];
  el.shape(xi, eta, N);
  mesh.element_nodes(ei, ej, nodes);
  Vec2 out{};
  for (int a = 0; a < el.nodes(); ++a) {
    out.x += N[a] * u[2 * static_cast<std::size_t>(nodes[a])];
    out.y += N[a] * u[2 * static_cast<std::size_t>(nodes[a]) + 1];
  }
  return out;
}

}  // namespace pdsim::fem
