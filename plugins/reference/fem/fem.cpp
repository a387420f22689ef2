// fem: the built-in reference solver of `pdsim compare`.  Static linear
// elasticity (plane stress or plane strain, whichever the scene's material
// reduced its stiffness to) on the PD scene's own geometry:
//
// - Mesh: every material cell of the lattice is one square element (or
//   refine x refine of them), Q4, Q8 serendipity (CalculiX's CPS8) or Q9,
//   so holes and notches follow the lattice's staircase (fem_mesh.hpp).
// - Stiffness per element: R(gamma) of theory.md §2 for the element's grain
//   (Model::continuum_stiffness: the physical material as the scene states
//   it, or the model's own continuum), thickness h; full Gauss integration
//   (exact on square elements).
// - Boundary conditions from the model's boundary groups (theory.md §8):
//   fictitious clamp layers outside an edge fix the nodes on that edge line,
//   over the rows (columns) the layers cover, for the group's components;
//   a fixed group of body points fixes every node of those cells; a traction
//   group loads the outer edges of its cells with consistent nodal forces.
//   Velocity groups make the problem dynamic: refused.  Damage is ignored:
//   it does not change the static elastic reference.
// - The free unknowns only (every prescribed displacement is zero), solved
//   by a multifrontal Cholesky on a nested dissection of the structured mesh
//   (fem_solver.hpp), or by Eigen's SimplicialLDLT (key `solver`).
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "fem_mesh.hpp"
#include "fem_solver.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/reference.hpp"
#include "pdsim/model/model.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {
namespace {

using fem::Element;
using fem::ElementType;
using fem::Mesh;

// Faces of a lattice cell.
enum Face { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3 };
constexpr int kFaceDi[4] = {-1, 1, 0, 0};
constexpr int kFaceDj[4] = {0, 0, -1, 1};

int face_of_side(Side side) {
  switch (side) {
    case Side::Left: return kLeft;
    case Side::Right: return kRight;
    case Side::Bottom: return kBottom;
    case Side::Top: break;
  }
  return kTop;
}

// Node numbers along face f of grid cell (i, j), in order of increasing
// coordinate: refine * order + 1 nodes.
std::vector<int> face_nodes(const Mesh& mesh, int i, int j, int f) {
  const int n = mesh.refine() * mesh.order();
  std::vector<int> out;
  out.reserve(n + 1);
  for (int k = 0; k <= n; ++k) {
    int I = 0, J = 0;
    if (f == kLeft || f == kRight) {
      I = (f == kLeft ? i : i + 1) * n;
      J = j * n + k;
    } else {
      I = i * n + k;
      J = (f == kBottom ? j : j + 1) * n;
    }
    out.push_back(mesh.node_at(I, J));
  }
  return out;
}

bool is_material(const Grid& g, int i, int j) {
  return g.inside(i, j) && g.kind(g.index(i, j)) == PointKind::Material;
}

// Element stiffness (2 nodes x 2 components, row-major, dof 2a + c) of a
// square element of side h with in-plane stiffness R and thickness t.
std::vector<double> element_stiffness(const Element& el, double h, const Stiffness& R, double t) {
  const int n = el.nodes(), nd = 2 * n;
  const double D[3][3] = {{R.R11, R.R12, R.R16}, {R.R12, R.R22, R.R26}, {R.R16, R.R26, R.R66}};
  std::vector<double> K(static_cast<std::size_t>(nd) * nd, 0.0);
  double gx[3], gw[3];
  const int ng = el.gauss_points();
  fem::gauss_rule(ng, gx, gw);
  const double jac = 2.0 / h, det = 0.25 * h * h;
  double N[Element::kMaxNodes], dxi[Element::kMaxNodes], deta[Element::kMaxNodes];
  for (int p = 0; p < ng; ++p) {
    for (int q = 0; q < ng; ++q) {
      el.shape(gx[p], gx[q], N, dxi, deta);
      const double w = gw[p] * gw[q] * det * t;
      // B (3 x nd): strain (xx, yy, engineering xy) from nodal displacements.
      std::vector<double> B(3 * static_cast<std::size_t>(nd), 0.0);
      for (int a = 0; a < n; ++a) {
        const double bx = dxi[a] * jac, by = deta[a] * jac;
        B[0 * nd + 2 * a] = bx;
        B[1 * nd + 2 * a + 1] = by;
        B[2 * nd + 2 * a] = by;
        B[2 * nd + 2 * a + 1] = bx;
      }
      for (int r = 0; r < nd; ++r) {
        double DB[3];
        for (int s = 0; s < 3; ++s) DB[s] = D[s][0] * B[r] + D[s][1] * B[nd + r] + D[s][2] * B[2 * nd + r];
        for (int c = 0; c < nd; ++c) {
          K[static_cast<std::size_t>(r) * nd + c] += w * (DB[0] * B[c] + DB[1] * B[nd + c] + DB[2] * B[2 * nd + c]);
        }
      }
    }
  }
  return K;
}

// Consistent nodal weights of a uniform load along one element edge of
// length h with order + 1 nodes: h/2 (1, 1) or h/6 (1, 4, 1).
std::vector<double> edge_weights(int order, double h) {
  if (order == 1) return {0.5 * h, 0.5 * h};
  return {h / 6.0, 4.0 * h / 6.0, h / 6.0};
}

// The face along which a traction group acts: its side, or for a region the
// one face every cell of the group has on the body's outline; -1 if none is.
int traction_face(const Grid& g, const BoundaryGroup& b) {
  if (b.side) return face_of_side(*b.side);
  int found = -1;
  for (int f = 0; f < 4; ++f) {
    bool all = true;
    for (auto c : b.cells) {
      if (is_material(g, g.i_of(c) + kFaceDi[f], g.j_of(c) + kFaceDj[f])) all = false;
    }
    if (all) {
      if (found >= 0) return -1;  // two candidates (a one-cell-thick region): ambiguous
      found = f;
    }
  }
  return found;
}

struct Solved {
  Mesh mesh;
  std::vector<double> u;  // 2 per node
};

class FemReference final : public ReferenceSolver {
 public:
  explicit FemReference(const PluginArgs& args) {
    const Params& p = args.params;
    refine_ = static_cast<int>(p.integer("refine"));
    const int order = static_cast<int>(p.integer("order"));
    type_ = order == 1 ? ElementType::Q4 : p.string("quadratic") == "q9" ? ElementType::Q9 : ElementType::Q8;
    simplicial_ = p.string("solver") == "simplicial";
    max_dofs_ = static_cast<std::size_t>(p.integer("max_dofs"));
    params_ = p;
  }

  ReferenceSolution solve(const Model& m) const override {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& b : m.boundaries) {
      if (b.type == BoundaryType::Velocity) {
        throw InputError("the FEM reference solves static problems; boundary '" + b.name +
                         "' prescribes a velocity (use fixed boundaries and tractions for pdsim compare)");
      }
    }
    const Grid& g = m.grid;
    auto solved = std::make_shared<Solved>(Solved{Mesh(g, type_, refine_), {}});
    const Mesh& mesh = solved->mesh;
    const Element& el = mesh.element();
    const int ne = el.nodes();
    const std::size_t nodes = mesh.node_count(), dofs = 2 * nodes;
    if (dofs > max_dofs_) {
      params_.fail("max_dofs", "the mesh has " + std::to_string(dofs) + " dofs (" + std::to_string(nodes) +
                                   " nodes), more than max_dofs = " + std::to_string(max_dofs_) +
                                   "; the direct solver needs about 1.4 kB per dof: coarsen the lattice, lower refine "
                                   "or order, or raise max_dofs");
    }
    const double h = mesh.element_size(), thickness = m.context.thickness;

    // --- prescribed (zero) displacements
    std::vector<unsigned char> fixed(dofs, 0);
    auto fix = [&](int node, const BoundaryGroup& b) {
      if (node < 0) return;
      if (b.constrain_x) fixed[2 * static_cast<std::size_t>(node)] = 1;
      if (b.constrain_y) fixed[2 * static_cast<std::size_t>(node) + 1] = 1;
    };
    int en[Element::kMaxNodes];
    for (const auto& b : m.boundaries) {
      if (b.type != BoundaryType::Fixed) continue;
      for (auto c : b.cells) {
        const int i = g.i_of(c), j = g.j_of(c);
        if (g.kind(c) == PointKind::Material) {
          // A body point: every node of its cell.
          for (int sj = 0; sj < refine_; ++sj) {
            for (int si = 0; si < refine_; ++si) {
              mesh.element_nodes(i * refine_ + si, j * refine_ + sj, en);
              for (int a = 0; a < ne; ++a) fix(en[a], b);
            }
          }
          continue;
        }
        // A fictitious layer point: the body's edge where it touches the body.
        for (int f = 0; f < 4; ++f) {
          if (!is_material(g, i + kFaceDi[f], j + kFaceDj[f])) continue;
          for (int node : face_nodes(mesh, i, j, f)) fix(node, b);
        }
      }
    }
    // Equations box by box of the nested dissection (fem_mesh.hpp), which
    // is the elimination order of both solvers' factors.
    const std::vector<fem::DissectionBox> boxes = fem::nested_dissection(mesh);
    std::vector<int> eq(dofs, -1);
    int neq = 0;
    std::size_t numbered = 0;
    for (const auto& box : boxes) {
      numbered += box.own.size();
      for (int n : box.own) {
        for (std::size_t d = 2 * static_cast<std::size_t>(n); d < 2 * static_cast<std::size_t>(n) + 2; ++d) {
          if (!fixed[d]) eq[d] = neq++;
        }
      }
    }
    if (numbered != nodes) throw std::logic_error("fem: the nested dissection misses nodes");

    // --- loads
    std::vector<double> F(static_cast<std::size_t>(neq), 0.0);
    auto load = [&](int node, Vec2 f) {
      if (node < 0) return;
      const int ex = eq[2 * static_cast<std::size_t>(node)], ey = eq[2 * static_cast<std::size_t>(node) + 1];
      if (ex >= 0) F[ex] += f.x;
      if (ey >= 0) F[ey] += f.y;
    };
    const std::vector<double> edge_w = edge_weights(el.order(), h);
    std::size_t body_force_groups = 0;
    for (const auto& b : m.boundaries) {
      if (b.type != BoundaryType::Traction) continue;
      const int f = traction_face(g, b);
      if (f >= 0) {
        // Edge traction on the face of each cell: consistent nodal forces.
        for (auto c : b.cells) {
          const std::vector<int> fn = face_nodes(mesh, g.i_of(c), g.j_of(c), f);
          for (int s = 0; s < refine_; ++s) {
            for (int k = 0; k <= el.order(); ++k) {
              load(fn[s * el.order() + k], thickness * edge_w[k] * b.traction);
            }
          }
        }
        continue;
      }
      // A region with no single outer face: the PD definition itself, body
      // force traction / dx over the cells (theory.md §8), as consistent forces.
      ++body_force_groups;
      double gx[3], gw[3], N[Element::kMaxNodes];
      const int ng = el.gauss_points();
      fem::gauss_rule(ng, gx, gw);
      std::vector<double> integral(ne, 0.0);
      for (int p = 0; p < ng; ++p) {
        for (int q = 0; q < ng; ++q) {
          el.shape(gx[p], gx[q], N);
          for (int a = 0; a < ne; ++a) integral[a] += gw[p] * gw[q] * 0.25 * h * h * N[a];
        }
      }
      const Vec2 body = (1.0 / g.dx()) * b.traction;
      for (auto c : b.cells) {
        if (g.kind(c) != PointKind::Material) continue;
        for (int sj = 0; sj < refine_; ++sj) {
          for (int si = 0; si < refine_; ++si) {
            mesh.element_nodes(g.i_of(c) * refine_ + si, g.j_of(c) * refine_ + sj, en);
            for (int a = 0; a < ne; ++a) load(en[a], thickness * integral[a] * body);
          }
        }
      }
    }

    // --- element matrices (one per grain: the elements are all the same square)
    std::map<int, std::vector<double>> stiffness;
    fem::LinearSystem sys;
    sys.mesh = &mesh;
    sys.boxes = &boxes;
    sys.eq = &eq;
    sys.equations = neq;
    sys.element = [&](int ei, int ej) -> const std::vector<double>& {
      const int grain = m.grain_of(mesh.cell_of_element(ei, ej));
      auto it = stiffness.find(grain);
      if (it == stiffness.end()) {
        it = stiffness.emplace(grain, element_stiffness(el, h, m.continuum_stiffness(grain), thickness)).first;
      }
      return it->second;
    };

    // --- solve
    const auto t_solve = std::chrono::steady_clock::now();
    fem::SolveFacts facts;
    std::vector<double>& u = solved->u;
    u.assign(dofs, 0.0);
    if (neq > 0) {
      const std::vector<double> x =
          simplicial_ ? fem::solve_simplicial(sys, F, facts) : fem::solve_multifrontal(sys, F, facts);
      for (std::size_t d = 0; d < dofs; ++d) {
        if (eq[d] >= 0) u[d] = x[eq[d]];
      }
    }
    const auto t_end = std::chrono::steady_clock::now();

    // --- the solution at the PD points and on the nodes
    ReferenceSolution out;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.ux.assign(g.cells(), nan);
    out.uy.assign(g.cells(), nan);
    for (auto c : m.points) {
      if (g.kind(c) != PointKind::Material) continue;
      const Vec2 v = fem::evaluate(mesh, u, g.position(c));
      out.ux[c] = v.x;
      out.uy[c] = v.y;
    }
    out.nodes.positions = mesh.positions();
    PointArray disp{"displacement", 3, false, {}, "m", "FEM displacement at the nodes"};
    disp.values.reserve(3 * nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      disp.values.push_back(u[2 * n]);
      disp.values.push_back(u[2 * n + 1]);
      disp.values.push_back(0.0);
    }
    out.nodes.arrays.push_back(std::move(disp));
    std::shared_ptr<const Solved> keep = solved;
    out.displacement_at = [keep](Vec2 p) { return fem::evaluate(keep->mesh, keep->u, p); };
    out.dofs = static_cast<std::size_t>(neq);
    auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    out.wall_seconds = seconds(t0, t_end);
    out.figures = {{"elements", static_cast<double>(mesh.element_count())},
                   {"nodes", static_cast<double>(nodes)},
                   {"nodes_per_element", static_cast<double>(ne)},
                   {"refine", static_cast<double>(refine_)},
                   {"constrained_dofs", static_cast<double>(dofs - static_cast<std::size_t>(neq))},
                   {"factor_nonzeros", facts.factor_entries},
                   {"body_force_groups", static_cast<double>(body_force_groups)},
                   {"setup_seconds", seconds(t0, t_solve)},
                   {"solve_seconds", seconds(t_solve, t_end)}};
    return out;
  }

 private:
  ElementType type_ = ElementType::Q8;
  int refine_ = 1;
  bool simplicial_ = false;
  std::size_t max_dofs_ = 0;
  Params params_;  // for the error that names max_dofs
};

void register_plugins(Registrar& r) {
  PluginDescriptor d;
  d.kind = PluginKind::Reference;
  d.name = "fem";
  d.description = "static linear elastic FEM on the PD lattice's cells (Q4/Q8/Q9), the reference of pdsim compare";
  d.schema.integer("order")
      .at_least(1)
      .at_most(2)
      .with_default(std::int64_t{2})
      .with_doc("element order: 1 (Q4, bilinear) or 2 (quadratic, see `quadratic`)");
  d.schema.string("quadratic")
      .one_of({"q8", "q9"})
      .with_default(std::string("q8"))
      .with_doc("order 2: q8 serendipity (as CalculiX CPS8) or q9 Lagrange");
  d.schema.integer("refine")
      .at_least(1)
      .at_most(16)
      .with_default(std::int64_t{1})
      .with_doc("elements per lattice cell and direction (r x r elements per cell)");
  d.schema.string("solver")
      .one_of({"multifrontal", "simplicial"})
      .with_default(std::string("multifrontal"))
      .with_doc(
          "linear solver: dense-front Cholesky on a nested dissection of the mesh, or Eigen's SimplicialLDLT (slower)");
  d.schema.integer("max_dofs")
      .at_least(1)
      .with_default(std::int64_t{8000000})
      .with_doc(
          "the largest system solved (2 per mesh node): a larger mesh is an input error rather than a run out of "
          "memory (the multifrontal solver took 1.4 kB per dof at 1.9 M dofs, so the default needs about 12 GB; on "
          "several ranks it runs on rank 0 alone)");
  d.create = [](const PluginArgs& a) { return std::make_unique<FemReference>(a); };
  r.add(std::move(d));
}

}  // namespace
}  // namespace pdsim

PDSIM_PLUGIN(pdsim::register_plugins)
