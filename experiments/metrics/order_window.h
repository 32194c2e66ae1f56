// Which points of an error-against-dt sweep enter the order fit, and the fitted order.
// A function of the numbers only (no solver, no problem), so two sweeps with the same
// errors get the same window and the same order, whoever produced them.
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

OrderWindow order_window(const OrderWindowInput& in);

}  // namespace solverlab
