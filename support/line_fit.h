// Least-squares straight line through (x, y) points, accumulated one point at a time:
// the energy drift rate (slope of the relative energy error against t) and the fitted
// order of convergence (slope of log error against log dt) are both this.
#pragma once

#include <cmath>

namespace solverlab {

class LineFit {
 public:
  void add(double x, double y) {
    n_ += 1, sx_ += x, sy_ += y, sxx_ += x * x, sxy_ += x * y, syy_ += y * y;
  }
  double count() const { return n_; }
  // 0 when fewer than two distinct x were added.
  double slope() const {
    const double d = n_ * sxx_ - sx_ * sx_;
    return d > 0 ? (n_ * sxy_ - sx_ * sy_) / d : 0;
  }
  // Root mean square of the residuals y - (a + slope x) about the fitted line:
  // sum r^2 = Syy - slope^2 Sxx with centred sums (0 with fewer than two points).
  double residual_rms() const {
    if (n_ < 2) return 0;
    const double syy_c = syy_ - sy_ * sy_ / n_, sxx_c = sxx_ - sx_ * sx_ / n_, b = slope();
    const double ss = syy_c - b * b * sxx_c;
    return ss > 0 ? std::sqrt(ss / n_) : 0;
  }

 private:
  double n_ = 0, sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0, syy_ = 0;
};

}  // namespace solverlab
