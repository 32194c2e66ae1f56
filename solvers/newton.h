// Newton's method for the one-stage implicit steps shared by implicit-euler (theta = 1)
// and implicit-midpoint (theta = 1/2):
//   solve  G(s2) = s2 - s1 - h f(t + theta h, m) = 0,   m = s1 + theta (s2 - s1)
//   with   dG/ds2 = I - theta h J(m)
// Full Newton (the Jacobian at every iterate), from the guess s2 = s1; converged when
// |ds2|_inf <= tol (1 + |s2|_inf). Dense LU (Eigen PartialPivLU) unless the problem's
// Jacobian is sparse (Eigen SparseLU; the sparse factorisation allocates, the dense
// path does not). A step that does not converge within max_iterations is a failure.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "solvers/solver.h"

namespace solverlab {

class ThetaNewton {
 public:
  ThetaNewton(double theta, double tolerance, int max_iterations)
      : theta_(theta), tolerance_(tolerance), max_iterations_(max_iterations) {}
  void reset(System& sys);
  StepResult solve(System& sys, double t, const State& s1, double h, State& s2);

 private:
  double theta_, tolerance_;
  int max_iterations_;
  bool sparse_ = false;
  State m_, fm_, residual_, correction_;
  Eigen::MatrixXd J_, M_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::SparseMatrix<double> Js_, Ms_, identity_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> sparse_lu_;
  bool pattern_analyzed_ = false;
};

// The options both implicit solvers take.
Parameters newton_options();

// The one-stage implicit method s2 = s1 + h f(t + theta h, s1 + theta (s2 - s1)):
// theta = 1 is implicit-euler, theta = 1/2 is implicit-midpoint (their files say more).
class ThetaMethod final : public Solver {
 public:
  ThetaMethod(double theta, int order, const Parameters& p)
      : order_(order), newton_(theta, p.get("tol"), int(p.get_integer("max_iterations"))) {}
  int order() const override { return order_; }
  int f_evals_per_step() const override { return -1; }
  void reset(System& sys, double, const State&, double) override { newton_.reset(sys); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    return newton_.solve(sys, t, s1, h, s2);
  }

 private:
  int order_;
  ThetaNewton newton_;
};

}  // namespace solverlab
