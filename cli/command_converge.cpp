// `solverlab converge PROBLEM --solver SPEC [--dts LIST | --dt-range LO:HI:N] --t-end T
//  [--set k=v]... [--format text|json]`: global error at T per dt and the fitted order
// (experiments/metrics/convergence.h says how the window and the round-off floor are found).
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/metrics/convergence.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {

int command_converge(const Args& args) {
  Arguments a(args, "converge", {"solver", "dts", "dt-range", "t-end", "set", "format", "max-steps"}, {});
  a.expect_positionals(1);
  const std::string format = a.value("format").value_or("text");
  if (format != "json" && format != "text")
    throw UsageError("converge: --format='" + format + "' is not valid; valid: text, json");
  ConvergenceRequest rq;
  rq.problem = a.positional(0, "PROBLEM (see `solverlab list`)");
  rq.settings = a.all("set");
  rq.solver = a.required("solver");
  rq.t_end = a.number("t-end");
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
    std::cout << "round-off takes over below dt=" << format_number(*c.roundoff_dt)
              << " (floor " << format_number(*c.roundoff_floor) << ")\n";
  return 0;
}

}  // namespace solverlab
