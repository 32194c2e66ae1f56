#include "solvers/newton.h"

#include <cmath>
#include <string>

namespace solverlab {

Parameters newton_options() {
  Parameters p;
  p.real("tol", 1e-10, 0, 1, "", "Newton stops when |ds2|_inf <= tol (1 + |s2|_inf)").min_open = true;
  p.integer("max_iterations", 20, 1, 1000, "Newton iterations before the step is a failure");
  return p;
}

void ThetaNewton::reset(System& sys) {
  const int n = sys.dim();
  for (State* v : {&m_, &fm_, &residual_, &correction_}) v->resize(n);
  sparse_ = sys.problem().jacobian_is_sparse();
  if (sparse_) {
    identity_.resize(n, n);
    identity_.setIdentity();
    pattern_analyzed_ = false;
  } else {
    J_.resize(n, n);
    M_.resize(n, n);
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
  }
}

StepResult ThetaNewton::solve(System& sys, double t, const State& s1, double h, State& s2) {
  const double te = t + theta_ * h;
  s2 = s1;
  double last = 0;
  for (int iteration = 1; iteration <= max_iterations_; ++iteration) {
    m_ = s1 + theta_ * (s2 - s1);
    sys.f(te, m_, fm_);
    residual_ = s2 - s1 - h * fm_;
    if (sparse_) {
      sys.sparse_jacobian(te, m_, Js_);
      Ms_ = identity_ - (theta_ * h) * Js_;
      if (!pattern_analyzed_) {
        sparse_lu_.analyzePattern(Ms_);
        pattern_analyzed_ = true;
      }
      sparse_lu_.factorize(Ms_);
      if (sparse_lu_.info() != Eigen::Success)
        return StepResult::fail("Newton: singular iteration matrix I - theta h J at t=" +
                                std::to_string(t));
      correction_ = sparse_lu_.solve(residual_);
    } else {
      sys.jacobian(te, m_, J_);
      M_.noalias() = -(theta_ * h) * J_;
      M_.diagonal().array() += 1.0;
      lu_.compute(M_);
      correction_ = lu_.solve(residual_);
    }
    s2 -= correction_;
    last = correction_.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(last))
      return StepResult::fail("Newton: non-finite iterate at t=" + std::to_string(t));
    if (last <= tolerance_ * (1 + s2.lpNorm<Eigen::Infinity>())) return {};
  }
  return StepResult::fail("Newton did not converge in " + std::to_string(max_iterations_) +
                          " iterations at t=" + std::to_string(t) +
                          " (last |ds2|_inf=" + std::to_string(last) + ")");
}

}  // namespace solverlab
