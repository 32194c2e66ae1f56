#include "experiments/metrics/order_note.h"

#include <cmath>

#include "support/format.h"

namespace solverlab {

std::string order_note(const Convergence& c) {
  if (!c.order || std::abs(*c.order - c.declared_order) <= order_tolerance) return "";
  const double p = c.declared_order;
  std::string note = "declared " + std::to_string(c.declared_order) + ", observed " +
                     format_order(*c.order) + ": ";
  // The window's points, coarse to fine (the window is contiguous in dt).
  std::vector<size_t> in;
  for (size_t i = 0; i < c.dts.size(); ++i)
    if (c.window_dt_max && c.dts[i] <= *c.window_dt_max && c.dts[i] >= *c.window_dt_min &&
        std::isfinite(c.errors[i]))
      in.push_back(i);
  if (in.size() >= 3) {
    const size_t a = in[in.size() - 2], b = in.back();
    const double finest = std::log(c.errors[a] / c.errors[b]) / std::log(c.dts[a] / c.dts[b]);
    if (std::abs(*c.order - p) - std::abs(finest - p) > order_tolerance)
      return note + "pre-asymptotic range (the slope over the two finest steps is " +
             format_order(finest) + ", nearer the declared order)";
  }
  if (c.horizon_periods && *c.horizon_periods >= 1 - 1e-9 &&
      std::abs(*c.horizon_periods - std::round(*c.horizon_periods)) < 1e-9 * *c.horizon_periods) {
    const long n = std::lround(*c.horizon_periods);
    return note + "full-period cancellation (T is " + std::to_string(n) + " whole period" +
           (n == 1 ? "" : "s") + ", over which the leading error term can cancel)";
  }
  if (in.size() < 3) return note + "only " + std::to_string(in.size()) + " points in the window";
  return note + "no cause found (neither a pre-asymptotic slope nor a whole number of periods)";
}

}  // namespace solverlab
