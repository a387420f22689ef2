#pragma once
// Linear solvers of the FEM reference for K u = F (K symmetric positive
// definite over the free unknowns).
//
// multifrontal: Cholesky on the nested-dissection boxes of the structured
// mesh (fem_mesh.hpp).  Each box gathers a dense front over the unknowns it
// eliminates and those on its outline: the element matrices of a leaf, the
// update matrices of an inner box's two halves.  It factors its own block
// (LLT), keeps L11 and L21 = F21 L11^-T, and hands the Schur complement
// F22 - L21 L21^T to its parent.  Dense kernels do the arithmetic, so the
// 200 x 100 Q8 plate (121 k unknowns) factors in a fraction of a second.
//
// simplicial: the same system assembled as a sparse matrix and factored by
// Eigen's SimplicialLDLT with its own (AMD) ordering: independent code, for
// cross-checks, and several times slower here.
#include <functional>
#include <string>
#include <vector>

#include "fem_mesh.hpp"

namespace pdsim::fem {

// The stiffness matrix of element (ei, ej): 2 nodes() x 2 nodes(),
// row-major, unknown 2 a + c for local node a and component c.
using ElementMatrix = std::function<const std::vector<double>&(int ei, int ej)>;

struct LinearSystem {
  const Mesh* mesh = nullptr;
  const std::vector<DissectionBox>* boxes = nullptr;
  // Equation of each nodal unknown (2 n + c), -1 where prescribed (u = 0);
  // numbered box by box in the order of `boxes`, own nodes in order.
  const std::vector<int>* eq = nullptr;
  int equations = 0;
  ElementMatrix element;
};

struct SolveFacts {
  double factor_entries = 0;  // nonzeros of the Cholesky factor
  double factor_seconds = 0;
};

// Solves K x = rhs (rhs and x over the equations).  Throws InputError when
// K is singular (boundary conditions that leave a rigid-body motion free).
std::vector<double> solve_multifrontal(const LinearSystem& sys, const std::vector<double>& rhs, SolveFacts& facts);
std::vector<double> solve_simplicial(const LinearSystem& sys, const std::vector<double>& rhs, SolveFacts& facts);

// The message of the singular case (both solvers).
[[noreturn]] void throw_singular();

}  // namespace pdsim::fem
