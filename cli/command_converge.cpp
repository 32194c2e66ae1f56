// `solverlab converge PROBLEM --solver SPEC [--dts LIST | --dt-range LO:HI:N] --t-end T
//  [--set k=v]... [--format text|json]`: global error at T per dt and the fitted order
// (experiments/metrics/convergence.h says how the window and the round-off floor are found).
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/horizon.h"
#include "experiments/metrics/convergence.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {

void define_converge(CLI::App& c) {
  add_problem(c);
  add_required(c, "--solver", "SPEC", "a fixed-step solver, NAME[:option=value,...] (`solverlab list`)");
  add_option(c, "--dts", "H1,H2,...", "the steps, a comma-separated list");
  add_option(c, "--dt-range", "LO:HI:N", "N steps from LO to HI, evenly spaced in log dt");
  add_t_end(c);
  add_settings(c);
  add_choice(c, "--format", {"text", "json"}, "how the result is written");
  add_max_steps(c);
  add_examples(c, {"solverlab converge harmonic --solver rk4 --dts 0.1,0.05,0.025 --t-end 10",
                   "solverlab converge kepler --solver velocity-verlet --dt-range 1e-3:1e-1:8 --periods 1",
                   "solverlab converge spring-pendulum --solver midpoint --dt-range 1e-3:1e-2:5 --t-end 5 --format json"});
}

int command_converge(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json"});
  ConvergenceRequest rq;
  rq.problem = a.required("PROBLEM");
  rq.settings = a.all("set");
  rq.solver = a.required("solver");
  rq.t_end = horizon(a).t_end;  // each dt is then rounded to a whole number of steps of T
  rq.max_steps = a.integer("max-steps", rq.max_steps, 1);
  if (a.has("dts") == a.has("dt-range")) throw UsageError("converge: give one of --dts, --dt-range");
  rq.dts = a.has("dts") ? parse_number_list(*a.value("dts"), "dts")
                        : parse_dt_range(*a.value("dt-range"));
  const Convergence c = converge(rq);
  if (format == "json") {
    std::cout << convergence_json(c) << "\n";
    return 0;
  }
  std::cout << c.solver << " on " << rq.problem << " at T=" << format_number(rq.t_end)
            << " (truth: " << c.truth << ", error bar " << format_number(c.reference_error_bar)
            << (c.truth_sufficient ? "" : ", INSUFFICIENT") << ")\n";
  for (size_t i = 0; i < c.dts.size(); ++i)
    std::cout << "  dt=" << format_number(c.dts[i]) << "  error=" << format_number(c.errors[i])
              << (c.failures[i].empty() ? "" : "  failed: " + c.failures[i]) << "\n";
  std::cout << "order " << (c.order ? format_number(*c.order) : "n/a (fewer than 2 points in the window)")
            << " (declared " << c.declared_order << ")";
  if (c.window_dt_max)
    std::cout << " over dt in [" << format_number(*c.window_dt_min) << ", "
              << format_number(*c.window_dt_max) << "]";
  std::cout << "\n";
  if (c.roundoff_dt)
    std::cout << "round-off from dt=" << format_number(*c.roundoff_dt)
              << " down (floor " << format_number(*c.roundoff_floor) << ")\n";
  return 0;
}

}  // namespace solverlab
