#include "experiments/metrics/order_window.h"

#include <algorithm>
#include <cmath>

#include "support/line_fit.h"

namespace solverlab {

OrderWindow order_window(const OrderWindowInput& in) {
  const size_t n = in.dts.size();
  OrderWindow w;
  w.in_window.assign(n, false);
  // Round-off: from coarse to fine, the first refinement that reduces a small error
  // less than half as fast as the declared order predicts.
  size_t usable = n;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double e0 = in.errors[i], e1 = in.errors[i + 1];
    if (!std::isfinite(e0) || !std::isfinite(e1) || e0 > 1e-8) continue;
    const double slope = std::log(e0 / std::max(e1, 1e-300)) / std::log(in.dts[i] / in.dts[i + 1]);
    if (slope < 0.5 * in.declared_order) {
      usable = i + 1;
      w.roundoff_from = i + 1;
      break;
    }
  }
  LineFit fit;
  for (size_t i = 0; i < usable; ++i) {
    const double e = in.errors[i];
    if (std::isfinite(e) && e < 1e-1 && e > 100 * in.reference_error_bar && e > 0) {
      fit.add(std::log(in.dts[i]), std::log(e));
      w.in_window[i] = true;
    }
  }
  if (fit.count() >= 2) w.order = fit.slope();
  return w;
}

}  // namespace solverlab
