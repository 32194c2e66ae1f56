#include "experiments/axis_range.h"

#include <cmath>

namespace solverlab {

std::optional<std::array<double, 2>> decades_around(const std::vector<double>& values) {
  double lo = INFINITY, hi = 0;
  for (double v : values)
    if (std::isfinite(v) && v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > 0)) return std::nullopt;
  // The 1e-9 margin: log10(1e-3) is -2.9999999999999996, whose floor would add a decade.
  return std::array<double, 2>{std::pow(10.0, std::floor(std::log10(lo) + 1e-9)),
                               std::pow(10.0, std::ceil(std::log10(hi) - 1e-9))};
}

}  // namespace solverlab
