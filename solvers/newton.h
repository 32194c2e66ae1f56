// Newton's method for the one-stage implicit steps shared by implicit-euler (theta = 1)
// and implicit-midpoint (theta = 1/2):
//   solve  G(s2) = s2 - s1 - h f(t + theta h, m) = 0,   m = s1 + theta (s2 - s1)
//   with   dG/ds2 = I - theta h J(m)
// from the guess s2 = s1. A step that does not converge within max_iterations is a failure.
// Two paths; path() says which one ran (`score`'s linear_solve):
// - Velocity-reduced, for mechanical problems with a band acceleration Jacobian (the rope
//   chain; Problem::acceleration_jacobian_bandwidth). With s = [q; v] and the unknown
//   w = v2 - v1, q2 = q1 + h (v1 + theta w) is eliminated exactly and Newton solves
//     w - h a(qm, vm) = 0,   qm = q1 + theta h (v1 + theta w),  vm = v1 + theta w,
//   whose matrix is  I - theta h da/dv - theta^2 h^2 da/dq  (Baraff & Witkin, "Large Steps
//   in Cloth Simulation", SIGGRAPH 1998, eq. 16, for theta = 1): half the size and banded,
//   factored by a band LU (solvers/band_lu.h) in O(n). No heap allocation per step.
//   Simplified Newton (Hairer & Wanner, Solving ODEs II, IV.8): the factorisation is kept
//   across iterations and steps, and renewed (the Jacobian at the current iterate, a new LU)
//   only when
//     there is none, h has changed (by more than 1e-6 h) or the last step failed;
//     a correction shrank by less than a factor 4 (|dw_k| > |dw_(k-1)|/4: slow contraction,
//       as when the chain has turned since the Jacobian was taken);
//     a step has taken four corrections from it without converging.
//   A correction from a kept matrix that grows is not taken: a matrix from an earlier step
//   restarts the step from w = 0 with a new one (as full Newton starts); after one from
//   this step, the rest of the step is full Newton (a new matrix at every iterate) from the
//   iterate before the growth. Converged when |ds2|_inf, or from the second correction on
//   the estimate rate/(1 - rate) |ds2|_inf of the remaining error (rate = |dw_k| /
//   |dw_(k-1)|, HW II IV.8 (8.10)), is <= tol (1 + |s2|_inf).
// - Full state, for every other problem: full Newton (the Jacobian at every iterate), dense
//   LU (Eigen PartialPivLU) unless the problem's Jacobian is sparse (Eigen SparseLU; the
//   sparse factorisation allocates, the dense path does not); converged when
//   |ds2|_inf <= tol (1 + |s2|_inf).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "solvers/solver.h"
#include "solvers/band_lu.h"

namespace solverlab {

class ThetaNewton {
 public:
  // allow_band = false keeps every problem on the full-state path (tests compare the two).
  ThetaNewton(double theta, double tolerance, int max_iterations, bool allow_band = true)
      : theta_(theta), tolerance_(tolerance), max_iterations_(max_iterations), allow_band_(allow_band) {}
  void reset(System& sys);
  StepResult solve(System& sys, double t, const State& s1, double h, State& s2);
  std::string path() const;  // which linear algebra the steps since reset() used

 private:
  StepResult solve_full_state(System& sys, double t, const State& s1, double h, State& s2);
  StepResult solve_velocity_reduced(System& sys, double t, const State& s1, double h, State& s2);
  bool renew_factorisation(System& sys, double te, double h);

  double theta_, tolerance_;
  int max_iterations_;
  bool allow_band_;
  bool sparse_ = false;
  // The velocity-reduced path: the band LU kept, the h it was built for, whether to renew it.
  bool band_ = false;
  BandLU band_lu_;
  double factored_h_ = 0;
  bool stale_ = true;
  State w_, a_, dw_;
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
  ThetaMethod(double theta, const Parameters& p)
      : newton_(theta, p.get("tol"), int(p.get_integer("max_iterations"))) {}
  void reset(System& sys, double, const State&, double) override { newton_.reset(sys); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    return newton_.solve(sys, t, s1, h, s2);
  }
  std::string linear_solve() const override { return newton_.path(); }

 private:
  ThetaNewton newton_;
};

}  // namespace solverlab
