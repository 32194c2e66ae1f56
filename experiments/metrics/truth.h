// What every error is measured against (docs/library-traps.md, "The truth."):
//   exact:     the problem's exact solution, error bar 0;
//   published: a state the scene publishes at t_end (Problem::published_states(): a test
//              set's reference solution, a periodic orbit's return), error bar 0, its
//              source in `note`;
//   reference: the solver declaring TruthRole::reference (odeint-rkf78) at rtol = atol =
//              1e-13, cross-checked against the one declaring ::cross_check (gsl-rk8pd) at
//              the same tolerance; their largest component difference is the error bar.
// A bar above 1e-9 relative to the state's max norm makes the truth insufficient: the
// experiments then say so instead of plotting a false floor. Each truth is computed once
// per process for a (problem, parameters, horizon) and reused.
#pragma once

#include <optional>
#include <string>

#include "problems/problem.h"
#include "solvers/solver.h"

namespace solverlab {

struct Truth {
  std::string kind;  // "exact", "published" or "reference"
  State state;       // at t_end
  double error_bar = 0;
  bool sufficient = true;
  std::string note;  // why it is insufficient, when it is; a published state's source
};

inline constexpr double truth_tolerance = 1e-13;
inline constexpr double truth_max_relative_bar = 1e-9;

const Truth& truth_at(const Problem& problem, double t_end);
// "odeint-rkf78/gsl-rk8pd": the reference and its cross-check, as captions name them.
std::string truth_label();
// What a caption says the errors are measured against, by Truth::kind: "the exact solution",
// "the published state" (a scene's, error bar 0) or "the odeint-rkf78/gsl-rk8pd reference".
std::string truth_words(const std::string& kind);
// Why a truth of error bar `error_bar` cannot decide whether an error meets `target`, or ""
// when it can: its bar is above the target, or `error` lies within the bar of the target
// (decided by less than the truth's own error). Every answer, table and caption that
// compares an error with a target says this sentence beside it.
std::string truth_insufficient_for(double error_bar, double target, std::optional<double> error = std::nullopt);
// The registered solver that declares the role (SolverProperties::truth); the first in
// registry order, so that a later registration cannot displace it.
std::string truth_solver(TruthRole role);

}  // namespace solverlab
