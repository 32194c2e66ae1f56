// One pass per Runge-Kutta stage (docs/performance.md, "rk4 stage fusion"): the next stage's argument and the
// running sum of the step written together, so that each k_i is read once, while it is
// still in cache, and is not needed afterwards (one k buffer instead of four). Eigen writes
// one expression per loop, so the two outputs are one hand-written loop. Byte model
// (state-sized arrays moved per call): read s1, k and acc, write stage and acc = 5
// (4 for the first call, which starts acc).
#pragma once

#include <Eigen/Dense>

namespace solverlab {

// stage = s1 + a k, and acc = s1 + b k (kStartSum: the first stage starts the sum) or
// acc += b k (every later stage).
template <bool kStartSum>
inline void stage_and_sum(const Eigen::VectorXd& s1, const Eigen::VectorXd& k, double a, double b,
                          Eigen::VectorXd& stage, Eigen::VectorXd& acc) {
  const double *s = s1.data(), *kk = k.data();
  double *st = stage.data(), *ac = acc.data();
  for (Eigen::Index i = 0, n = s1.size(); i < n; ++i) {
    st[i] = s[i] + a * kk[i];
    ac[i] = (kStartSum ? s[i] : ac[i]) + b * kk[i];
  }
}

}  // namespace solverlab
