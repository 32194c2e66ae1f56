// `solverlab stability PROBLEM --solver SPEC --t-end T [--set k=v]... [--format text|json]`:
// the largest stable dt under the documented criterion (experiments/metrics/stability.h).
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/horizon.h"
#include "experiments/metrics/stability.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {

void define_stability(CLI::App& c) {
  add_problem(c);
  add_required(c, "--solver", "SPEC", "a solver, NAME[:option=value,...] (`solverlab list`)");
  add_t_end(c);
  add_settings(c);
  add_choice(c, "--format", {"text", "json"}, "how the result is written");
  add_examples(c, {"solverlab stability harmonic --solver euler --t-end 50",
                   "solverlab stability rope-chain --solver velocity-verlet --t-end 5 --set stiffness=1e4",
                   "solverlab stability dahlquist --solver rk4 --t-end 100 --format json"});
}

int command_stability(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json"});
  StabilityRequest rq;
  rq.problem = a.required("PROBLEM");
  rq.settings = a.all("set");
  rq.solver = a.required("solver");
  rq.t_end = horizon(a).t_end;
  const Stability s = stability(rq);
  if (format == "json") {
    std::cout << stability_json(s) << "\n";
    return 0;
  }
  std::cout << s.solver << " on " << rq.problem << " over T=" << format_number(rq.t_end) << "\n";
  if (!s.max_stable_dt) {
    std::cout << "no stable dt in the searched range [" << format_number(rq.t_end * 1e-7) << ", "
              << format_number(s.dt_max) << "]\n";
  } else if (s.limit_above_search) {
    std::cout << "stable at every dt searched, up to dt=" << format_number(s.dt_max) << "\n";
  } else if (s.horizon_dependent) {
    std::cout << "no stability limit independent of the horizon: the largest stable dt is "
              << format_number(*s.max_stable_dt) << " at T but "
              << (s.max_stable_dt_4t ? format_number(*s.max_stable_dt_4t) : "none") << " at 4T\n"
              << "(errors grow slowly at any dt; the method has no stability interval here)\n";
  } else {
    std::cout << "largest stable dt " << format_number(*s.max_stable_dt);
    if (s.omega_max_dt) std::cout << "  (omega_max dt = " << format_number(*s.omega_max_dt) << ")";
    std::cout << "\n";
  }
  std::cout << "criterion: " << s.criterion << "\n";
  return 0;
}

}  // namespace solverlab
