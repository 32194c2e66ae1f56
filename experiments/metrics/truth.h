// What every error is measured against (issue 4, docs/library-traps.md "Which reference for
// which job"):
//   exact:     the problem's exact solution, error bar 0;
//   reference: the solver declaring TruthRole::reference (odeint-rkf78) at rtol = atol =
//              1e-13, cross-checked against the one declaring ::cross_check (gsl-rk8pd) at
//              the same tolerance; their largest component difference is the error bar.
// A bar above 1e-9 relative to the state's max norm makes the truth insufficient: the
// experiments then say so instead of plotting a false floor. Each truth is computed once
// per process for a (problem, parameters, horizon) and reused.
#pragma once

#include <string>

#include "problems/problem.h"
#include "solvers/solver.h"

namespace solverlab {

struct Truth {
  std::string kind;  // "exact" or "reference"
  State state;       // at t_end
  double error_bar = 0;
  bool sufficient = true;
  std::string note;  // why it is insufficient, when it is
};

inline constexpr double truth_tolerance = 1e-13;
inline constexpr double truth_max_relative_bar = 1e-9;

const Truth& truth_at(const Problem& problem, double t_end);
// "odeint-rkf78/gsl-rk8pd": the reference and its cross-check, as captions name them.
std::string truth_label();
// The registered solver that declares the role (SolverProperties::truth); the first in
// registry order, so that a later registration cannot displace it.
std::string truth_solver(TruthRole role);

}  // namespace solverlab
