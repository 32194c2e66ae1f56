#include "cli/horizon.h"

#include <cmath>
#include <iostream>

#include "problems/registry.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {

Horizon horizon(const Arguments& a) {
  const std::string command = a.command();
  if (a.has("t-end") == a.has("periods"))
    throw UsageError(command + ": give --t-end T or --periods N (one of them)");
  Horizon h;
  if (a.has("t-end")) {
    h.t_end = a.number("t-end");
    return h;
  }
  const double n = a.number("periods");
  if (!(n > 0) || !std::isfinite(n))
    throw UsageError(command + ": --periods must be a positive finite number, got " + *a.value("periods"));
  const auto problem = make_problem(a.required("PROBLEM"), a.all("set"));
  const auto period = problem->period();
  if (!period)
    throw UsageError(command + ": " + problem->name() +
                     " has no natural period with these parameters; give --t-end T");
  h.periods = n;
  h.period = period->value;
  h.t_end = n * period->value;
  return h;
}

double whole_step(const Horizon& h, double dt, const std::string& command) {
  if (!h.periods || !(dt > 0) || !std::isfinite(dt) || dt > h.t_end) return dt;  // validated later
  const double steps = std::max(1.0, std::round(h.t_end / dt));
  const double rounded = h.t_end / steps;
  if (rounded != dt)
    std::cerr << command << ": --periods " << format_number(*h.periods) << " is T = " << format_number(h.t_end)
              << "; dt " << format_number(dt) << " rounded to " << format_number(rounded) << " ("
              << format_number(steps) << " steps)\n";
  return rounded;
}

}  // namespace solverlab
