#pragma once
// The FEM reference's mesh: structured square elements aligned with the PD
// lattice.  Every material cell of the grid is one element, or r x r
// elements when refined; holes and notches therefore follow the lattice's
// staircase.  Nodes live on a lattice of spacing h / p (h the element size,
// p the element order), indexed (I, J) from the lower-left corner of grid
// cell (0, 0); an element (ei, ej) uses the nodes (ei p + li, ej p + lj),
// 0 <= li, lj <= p.  Only the nodes some element uses are numbered.
#include <array>
#include <cstddef>
#include <vector>

#include "pdsim/lattice/grid.hpp"

namespace pdsim::fem {

enum class ElementType { Q4, Q8, Q9 };

// Shape functions of one element type on the reference square [-1, 1]^2.
class Element {
 public:
  static constexpr int kMaxNodes = 9;
  explicit Element(ElementType type);

  ElementType type() const { return type_; }
  int order() const { return order_; }
  int nodes() const { return static_cast<int>(li_.size()); }
  // Local node a sits at node-lattice offset (li(a), lj(a)), 0..order.
  int li(int a) const { return li_[a]; }
  int lj(int a) const { return lj_[a]; }
  // N, dN/dxi, dN/deta at (xi, eta); arrays of nodes() entries.
  void shape(double xi, double eta, double* N, double* dN_dxi = nullptr, double* dN_deta = nullptr) const;
  // Gauss points per direction that integrate the stiffness exactly on a
  // square element (2 for Q4, 3 for Q8 and Q9).
  int gauss_points() const { return order_ + 1; }

 private:
  ElementType type_;
  int order_;
  std::vector<int> li_, lj_;
};

// Gauss-Legendre points and weights on [-1, 1] (n = 1..3).
void gauss_rule(int n, double* points, double* weights);

class Mesh {
 public:
  // Elements on the Material cells of `grid`, each cell split refine x refine.
  Mesh(const Grid& grid, ElementType type, int refine);

  const Grid& grid() const { return grid_; }
  const Element& element() const { return element_; }
  int refine() const { return refine_; }
  int order() const { return element_.order(); }
  double element_size() const { return h_; }

  // Elements.
  int elements_x() const { return ex_; }
  int elements_y() const { return ey_; }
  bool element_exists(int ei, int ej) const {
    return ei >= 0 && ej >= 0 && ei < ex_ && ej < ey_ &&
           grid_.kind(grid_.index(ei / refine_, ej / refine_)) == PointKind::Material;
  }
  std::ptrdiff_t cell_of_element(int ei, int ej) const { return grid_.index(ei / refine_, ej / refine_); }
  std::size_t element_count() const { return element_count_; }
  // Node numbers of element (ei, ej) in local order.
  void element_nodes(int ei, int ej, int* out) const;
  Vec2 element_centre(int ei, int ej) const { return {corner_.x + (ei + 0.5) * h_, corner_.y + (ej + 0.5) * h_}; }

  // Nodes.
  std::size_t node_count() const { return positions_.size(); }
  const std::vector<Vec2>& positions() const { return positions_; }
  int nodes_x() const { return nx_nodes_; }
  int nodes_y() const { return ny_nodes_; }
  // Node number at node-lattice point (I, J), -1 if no element uses it.
  int node_at(int I, int J) const {
    if (I < 0 || J < 0 || I >= nx_nodes_ || J >= ny_nodes_) return -1;
    return node_id_[static_cast<std::size_t>(J) * nx_nodes_ + I];
  }

  // The element containing p and p's local coordinates there; false when no
  // element does (a point on a shared edge may pick either neighbour: the
  // field is continuous).
  bool locate(Vec2 p, int& ei, int& ej, double& xi, double& eta) const;

 private:
  Grid grid_;  // a copy: the mesh may outlive the model
  Element element_;
  int refine_;
  double h_;
  Vec2 corner_;
  int ex_ = 0, ey_ = 0;
  int nx_nodes_ = 0, ny_nodes_ = 0;
  std::size_t element_count_ = 0;
  std::vector<int> node_id_;
  std::vector<Vec2> positions_;
};

// Nested dissection of the node lattice: a box of elements is split at its
// middle element line, recursively, down to boxes of at most 2 x 2
// elements.  A box owns the nodes strictly inside it (and those on its
// sides that are sides of the whole lattice): a leaf all of them, an inner
// box those of its separator line, which are eliminated after both halves.
// On these structured meshes it gives a sparser Cholesky factor than
// minimum degree (12.1 M against 14.5 M nonzeros for the 200 x 100 Q8
// plate) and dense fronts of a few hundred unknowns at most.
struct DissectionBox {
  int e0 = 0, e1 = 0, f0 = 0, f1 = 0;  // elements [e0, e1) x [f0, f1)
  int child[2] = {-1, -1};             // both -1 for a leaf
  std::vector<int> own;                // nodes eliminated here
  std::vector<int> boundary;           // nodes on the box's outline owned by ancestors
  bool leaf() const { return child[0] < 0; }
};
// Children before parents; the last box is the whole lattice.
std::vector<DissectionBox> nested_dissection(const Mesh& mesh);

// Displacement (ux, uy) at p interpolated with the element shape functions
// from nodal values u[2 n], u[2 n + 1]; NaN outside the mesh.
Vec2 evaluate(const Mesh& mesh, const std::vector<double>& u, Vec2 p);

}  // namespace pdsim::fem
