// Least-squares straight line through (x, y) points, accumulated one point at a time:
// the energy drift rate (slope of the relative energy error against t) and the fitted
// order of convergence (slope of log error against log dt) are both this.
#pragma once

namespace solverlab {

class LineFit {
 public:
  void add(double x, double y) {
    n_ += 1, sx_ += x, sy_ += y, sxx_ += x * x, sxy_ += x * y;
  }
  double count() const { return n_; }
  // 0 when fewer than two distinct x were added.
  double slope() const {
    const double d = n_ * sxx_ - sx_ * sx_;
    return d > 0 ? (n_ * sxy_ - sx_ * sy_) / d : 0;
  }

 private:
  double n_ = 0, sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0;
};

}  // namespace solverlab
