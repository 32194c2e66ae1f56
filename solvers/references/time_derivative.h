// df/dt for the Jacobian callbacks of rosenbrock4, GSL bsimp, msbdf and *imp: zero when
// the user declares the problem autonomous (option autonomous=true), else a forward
// difference (f(t + d, s) - f(t, s)) / d, d = sqrt(eps) max(1, |t|): 2 f-evaluations,
// counted through System like every other.
#pragma once

#include <cmath>
#include <limits>

#include "solvers/system.h"

namespace solverlab {

inline void time_derivative(System& sys, bool autonomous, double t, const State& s, State& f0,
                            State& f1, State& dfdt) {
  dfdt.setZero(s.size());
  if (autonomous) return;
  const double d = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(t));
  f0.resize(s.size());
  f1.resize(s.size());
  sys.f(t, s, f0);
  sys.f(t + d, s, f1);
  dfdt = (f1 - f0) / d;
}

}  // namespace solverlab
