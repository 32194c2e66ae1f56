#include "solvers/system.h"

#include <cmath>
#include <limits>

namespace solverlab {

void System::jacobian(double t, const State& s, Eigen::MatrixXd& J) {
  ++jac_evals_;
  if (problem_.has_jacobian()) {
    problem_.jacobian(t, s, J);
    return;
  }
  // Central differences with the step that balances truncation (h^2) against
  // round-off (eps/h): h = cbrt(eps) * max(1, |s_j|).
  const int n = dim();
  J.resize(n, n);
  probe_ = s;
  f_plus_.resize(n);
  f_minus_.resize(n);
  const double base = std::cbrt(std::numeric_limits<double>::epsilon());
  for (int j = 0; j < n; ++j) {
    const double h = base * std::max(1.0, std::abs(s[j]));
    probe_[j] = s[j] + h;
    f(t, probe_, f_plus_);
    probe_[j] = s[j] - h;
    f(t, probe_, f_minus_);
    probe_[j] = s[j];
    J.col(j) = (f_plus_ - f_minus_) / (2 * h);
  }
}

void System::sparse_jacobian(double t, const State& s, Eigen::SparseMatrix<double>& J) {
  if (problem_.has_jacobian() && problem_.jacobian_is_sparse()) {
    ++jac_evals_;
    problem_.sparse_jacobian(t, s, J);
    return;
  }
  Eigen::MatrixXd dense;
  jacobian(t, s, dense);
  J = dense.sparseView();
}

}  // namespace solverlab
