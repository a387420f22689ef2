#pragma once
// Eigen, included once through here.  GCC 12 reports false
// "-Wmaybe-uninitialized" (and, in sanitizer builds, "-Wuninitialized")
// warnings inside its own AVX-512 intrinsic headers when Eigen's vectorised
// kernels are inlined (GCC bug 105593); the diagnostics are switched off for
// those headers only.
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__)  // clang has neither the bug nor the warning group
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#include <Eigen/Core>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#pragma GCC diagnostic pop
