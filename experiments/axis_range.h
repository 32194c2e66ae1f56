// A log axis' range that fits its data: whole decades around the values, so that a figure is
// not stretched by one outlier nor cut at a data point.
#pragma once

#include <array>
#include <optional>
#include <vector>

namespace solverlab {

// [10^floor(log10 min), 10^ceil(log10 max)] of the positive finite values; unset when there
// are none. A value that is a power of ten is its own bound.
std::optional<std::array<double, 2>> decades_around(const std::vector<double>& values);

}  // namespace solverlab
