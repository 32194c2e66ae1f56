// A run's horizon T: given directly, or as N natural periods of the problem
// (Problem::period: harmonic, kepler without softening, spring-pendulum's swing, dahlquist
// on the imaginary axis), when a fixed step is rounded to a whole number of steps of T.
// Shared by the command line (cli/horizon.h: --t-end, --periods) and the plan files
// (experiments/plan.h: t_end, periods), so both round and refuse the same way.
#pragma once

#include <optional>
#include <string>

#include "problems/problem.h"

namespace solverlab {

struct Horizon {
  double t_end = 0;
  std::optional<double> periods;  // N, when given in periods
  double period = 0;              // the problem's, with periods
};

// N periods of `problem` (N positive and finite, checked by the caller); throws
// UsageError "<who>: <problem> has no natural period with these parameters; <instead>"
// when it has none (no "<who>: " when who is empty).
Horizon periods_horizon(const Problem& problem, double n, const std::string& who, const std::string& instead);
// dt as the run will take it: unchanged with a direct T; in periods, T / round(T / dt).
double rounded_step(const Horizon& h, double dt);

}  // namespace solverlab
