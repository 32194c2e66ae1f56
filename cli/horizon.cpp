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
  return periods_horizon(*problem, n, command, "give --t-end T");
}

double whole_step(const Horizon& h, double dt, const std::string& command) {
  const double rounded = rounded_step(h, dt);
  if (std::isfinite(dt) && rounded != dt)  // (a NaN dt is refused later, unrounded)
    std::cerr << command << ": --periods " << format_number(*h.periods) << " is T = " << format_significant(h.t_end, 4)
              << "; dt " << format_number(dt) << " rounded to " << format_significant(rounded, 4) << " ("
              << format_number(std::round(h.t_end / rounded)) << " steps)\n";
  return rounded;
}

}  // namespace solverlab
