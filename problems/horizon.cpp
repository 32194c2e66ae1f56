#include "problems/horizon.h"

#include <algorithm>
#include <cmath>

#include "support/errors.h"

namespace solverlab {

Horizon periods_horizon(const Problem& problem, double n, const std::string& who, const std::string& instead) {
  const auto period = problem.period();
  if (!period)
    throw UsageError((who.empty() ? "" : who + ": ") + problem.name() + " has no natural period with these parameters; " + instead);
  Horizon h;
  h.periods = n;
  h.period = period->value;
  h.t_end = n * period->value;
  return h;
}

double rounded_step(const Horizon& h, double dt) {
  if (!h.periods || !(dt > 0) || !std::isfinite(dt) || dt > h.t_end) return dt;  // validated later
  return h.t_end / std::max(1.0, std::round(h.t_end / dt));
}

}  // namespace solverlab
