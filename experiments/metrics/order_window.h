// Which points of an error-against-dt sweep enter the order fit, and the fitted order.
// A function of the numbers only (no solver, no problem), so two sweeps with the same
// errors get the same window and the same order, whoever produced them. The rule, from
// the coarsest dt to the finest:
//   - errors of 1e-1 and above are pre-asymptotic: left out;
//   - the window ends at the first error at a floor: at or below 100 x the truth's error
//     bar (it measures the truth), or below the round-off floor estimate of its run
//     (roundoff_floor_estimate); noise there differs between implementations of one
//     algorithm and must not move the order;
//   - the window also ends where a small error (<= 1e-8) stops falling at least half as
//     fast as the declared order predicts (a floor the estimate did not foresee).
// Points past the end never enter the fit, even if noise lifts them back up.
#pragma once

#include <optional>
#include <vector>

namespace solverlab {

struct OrderWindowInput {
  std::vector<double> dts;     // decreasing
  std::vector<double> errors;  // per dt; NaN where the run failed
  int declared_order = 0;
  double reference_error_bar = 0;  // the truth's error bar (0 for an exact solution)
  double t_end = 0;                // the horizon: a run of dt takes t_end / dt steps
  double state_scale = 1;          // the max norm of the state, the size rounding is relative to
};

struct OrderWindow {
  std::vector<bool> in_window;            // per point
  std::optional<double> order;            // null with fewer than 2 points in the window
  std::optional<size_t> roundoff_from;    // the first point in the round-off regime
};

// The rounding a run of t_end / dt steps can accumulate: each step rounds the state to
// machine epsilon relative, and the worst case adds them up linearly (on kepler the
// orbit's shear makes it so: rk4 and odeint-rk4 differ by 1e-12 after 1e4 steps).
double roundoff_floor_estimate(double dt, double t_end, double state_scale);

OrderWindow order_window(const OrderWindowInput& in);

}  // namespace solverlab
