// LU factorisation with partial pivoting of a BandMatrix (support/band_matrix.h), in place,
// by SUNDIALS' dense band routines SUNDlsMat_bandGBTRF / SUNDlsMat_bandGBTRS
// (sundials_band.h, the kernels of CVODE's band linear solver): O(n lower (lower + upper))
// to factor, O(n (2 lower + upper)) to solve, no allocation after construction. Used by the
// implicit solvers' velocity-reduced Newton (solvers/newton.h). SUNDIALS reports a zero
// pivot but not a non-finite one: factor() checks both.
#pragma once

#include <sundials/sundials_types.h>

#include <Eigen/Dense>
#include <vector>

#include "support/band_matrix.h"

namespace solverlab {

class BandLU {
 public:
  BandLU() = default;
  BandLU(int n, int lower, int upper) : matrix_(n, lower, upper), pivots_(size_t(n)) {}
  BandMatrix& matrix() { return matrix_; }
  // Afterwards matrix() holds the factors. False for a singular matrix (a zero or
  // non-finite pivot).
  bool factor();
  // x <- A^-1 x, after a successful factor().
  void solve(Eigen::VectorXd& x);

 private:
  BandMatrix matrix_;
  std::vector<sunindextype> pivots_;
};

}  // namespace solverlab
