// Convergence of one solver on one problem (`solverlab converge`, the convergence
// experiment): the global error at T against the truth for each dt, and the order
// fitted by least squares on log(error) against log(dt) over the asymptotic window
// (experiments/metrics/order_window.h: below 1e-1, ending at the truth's or round-off's
// floor, or where a small error stops falling at the declared rate).
// The round-off floor, when reached, is the smallest error measured.
#pragma once

#include <optional>
#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

struct ConvergenceRequest {
  std::string problem;
  std::vector<std::string> settings;
  std::string solver;
  std::vector<double> dts;  // any order; each is rounded to a whole number of steps of T
  double t_end = 0;
  long max_steps = 1000000000;  // the step budget of each run (RunOptions::max_steps)
};

struct Convergence {
  std::string solver;
  int declared_order = 0;
  std::vector<double> dts, errors;  // dts decreasing; error NaN where the run failed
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
};

void validate(const ConvergenceRequest& request);
Convergence converge(const ConvergenceRequest& request);
std::string convergence_json(const Convergence& c);

// "LO:HI:N": N log-spaced values from LO to HI; throws UsageError when malformed.
std::vector<double> parse_dt_range(const std::string& text);
// "a,b,c"
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

}  // namespace solverlab
