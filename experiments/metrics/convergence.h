// Convergence of one solver on one problem (`solverlab converge`, the convergence
// experiment): the global error at T against the truth for each dt, and the order
// fitted by least squares on log(error) against log(dt) over the asymptotic window
// (experiments/metrics/order_window.h: below 1e-1, ending at the truth's or round-off's
// floor, or where a small error stops falling at the declared rate).
// The round-off floor, when reached, is the smallest error measured.
// An adaptive solver is swept over tolerances instead: each run's mean step
// T/steps takes the place of dt, so its fitted order is comparable with a fixed-step
// method's and with its own declared order; the error's slope against the tolerance is
// reported beside it (1 when the error is proportional to the tolerance).
#pragma once

#include <optional>
#include <string>
#include <vector>
#include "support/errors.h"
#include "support/progress.h"

namespace solverlab {

struct ConvergenceRequest {
  std::string problem;
  std::vector<std::string> settings;
  std::string solver;
  std::vector<double> dts;  // any order; each is rounded to a whole number of steps of T
  double t_end = 0;
  long max_steps = 1000000000;  // the step budget of each run (RunOptions::max_steps)
  std::vector<double> tols = {};  // for an adaptive solver, in place of dts (rtol = atol = tol)
};

struct Convergence {
  std::string solver;
  int declared_order = 0;  // on the scene's force type (solvers/solver.h: order_for)
  std::string order_condition;  // why it is below Solver::order() ("" when it is not)
  std::vector<double> dts, errors;  // dts decreasing (adaptive: the mean step T/steps); error NaN where the run failed
  std::vector<double> tols;         // adaptive: the tolerance of each point (empty for fixed-step)
  std::vector<long> steps;          // per point
  std::vector<std::string> failures;
  std::vector<long> f_evals;        // per dt, counted by the harness
  std::optional<double> order;      // null with fewer than 2 points in the window
  std::optional<double> window_dt_max, window_dt_min;
  std::optional<double> roundoff_floor;  // the error where round-off takes over
  std::optional<double> roundoff_dt;     // the largest dt in the round-off regime
  std::string truth;
  double reference_error_bar = 0;
  bool truth_sufficient = true;
  std::optional<double> horizon_periods;  // T in the problem's natural periods, when it has one
  std::optional<double> tolerance_slope;  // adaptive: d log(error) / d log(tol) over the window
  double state_scale = 1;  // |truth at T|_inf: the size each step's rounding is relative to
};

void validate(const ConvergenceRequest& request);
// progress: steps done of all the dts' steps (a run's cost is its step count), or for
// tolerances, whose step counts are not known ahead, runs done.
Convergence converge(const ConvergenceRequest& request, const ProgressReport& progress = {});
std::string convergence_json(const Convergence& c);

// "LO:HI:N": N log-spaced values from LO to HI; throws UsageError when malformed, naming
// the option (`what`, e.g. "dt-range").
std::vector<double> parse_dt_range(const std::string& text, const std::string& what = "dt-range");
// "a,b,c"
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

}  // namespace solverlab
