// The harness's view of a problem while it is being solved: every f, acceleration and
// Jacobian evaluation goes through here and is counted, for hand-written solvers and
// library references alike (docs/architecture.md: "Work is counted in the harness, not in the libraries").
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <optional>

#include "problems/problem.h"

namespace solverlab {

class System {
 public:
  explicit System(const Problem& problem) : problem_(problem) {}

  const Problem& problem() const { return problem_; }
  int dim() const { return problem_.dim(); }
  int position_count() const { return problem_.position_count(); }

  // dotFinder, counted as one f evaluation.
  void f(double t, const State& s, State& sdot) {
    ++f_evals_;
    problem_.f(t, s, sdot);
  }
  // applyAllForces, counted as one f evaluation (it is the expensive half of f).
  void acceleration(double t, ConstVector q, ConstVector v, Vector a) {
    ++f_evals_;
    problem_.acceleration(t, q, v, a);
  }
  // df/ds: analytic when the problem has it, else central differences (2 dim f
  // evaluations, counted as such). Counted as one Jacobian evaluation either way.
  void jacobian(double t, const State& s, Eigen::MatrixXd& J);
  void sparse_jacobian(double t, const State& s, Eigen::SparseMatrix<double>& J);
  // cq da/dq + cv da/dv added into `band` (Problem::add_acceleration_jacobian), counted as
  // one Jacobian evaluation.
  void add_acceleration_jacobian(double t, const State& s, double cq, double cv, BandMatrix& band) {
    ++jac_evals_;
    problem_.add_acceleration_jacobian(t, s, cq, cv, band);
  }

  // The linear algebra of an implicit step: an LU factorisation of an iteration matrix, and
  // a solve with one. The hand-written Newton counts its own (solvers/newton.cpp); a library
  // reports what its statistics give (CVODE's CVodeGetNumLinSolvSetups), or, where nothing
  // is observable, says so: the count is then unknown, never 0.
  void count_factorisation() { ++factorisations_; }
  void count_linear_solves(long n) { linear_solves_ += n; }
  void linear_algebra_unobserved() { linear_algebra_observed_ = false; }

  long f_evals() const { return f_evals_; }
  long jac_evals() const { return jac_evals_; }
  std::optional<long> factorisations() const {
    return linear_algebra_observed_ ? std::optional<long>(factorisations_) : std::nullopt;
  }
  std::optional<long> linear_solves() const {
    return linear_algebra_observed_ ? std::optional<long>(linear_solves_) : std::nullopt;
  }

 private:
  const Problem& problem_;
  long f_evals_ = 0;
  long jac_evals_ = 0;
  long factorisations_ = 0, linear_solves_ = 0;
  bool linear_algebra_observed_ = true;
  State probe_, f_plus_, f_minus_;  // finite-difference workspace, sized on first use
};

}  // namespace solverlab
