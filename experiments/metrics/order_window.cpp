#include "experiments/metrics/order_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/line_fit.h"

namespace solverlab {

double roundoff_floor_estimate(double dt, double t_end, double state_scale) {
  const double steps = std::max(1.0, std::round(t_end / dt));
  return std::numeric_limits<double>::epsilon() * steps * std::max(state_scale, 1e-300);
}

OrderWindow order_window(const OrderWindowInput& in) {
  const size_t n = in.dts.size();
  OrderWindow w;
  w.in_window.assign(n, false);
  std::optional<size_t> last;  // the previous point taken into the window
  for (size_t i = 0; i < n; ++i) {
    const double e = in.errors[i];
    if (!std::isfinite(e) || e >= 1e-1) continue;
    const double roundoff = roundoff_floor_estimate(in.dts[i], in.t_end, in.state_scale);
    if (e <= 100 * in.reference_error_bar) break;  // the truth's floor
    if (e <= roundoff) {
      w.roundoff_from = i;
      break;
    }
    if (last && in.errors[*last] <= 1e-8) {
      const double slope = std::log(in.errors[*last] / e) / std::log(in.dts[*last] / in.dts[i]);
      if (slope < 0.5 * in.declared_order) {
        w.roundoff_from = i;
        break;
      }
    }
    w.in_window[i] = true;
    last = i;
  }
  LineFit fit;
  for (size_t i = 0; i < n; ++i)
    if (w.in_window[i]) fit.add(std::log(in.dts[i]), std::log(in.errors[i]));
  if (fit.count() >= 2) w.order = fit.slope();
  return w;
}

}  // namespace solverlab
