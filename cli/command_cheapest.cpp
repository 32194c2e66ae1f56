// `solverlab cheapest PROBLEM --target-error E --solver A [--solver B ...] --t-end T
//  [--set k=v]... [--metric final|energy] [--format text|json|csv] [--out FILE] [--force]
//  [--max-steps N] [--repeat N]`: per solver, the cheapest run meeting the target (the
// largest dt that is a whole number of steps of T, or the loosest tol), with its cost and
// the neighbouring run that misses the target (experiments/metrics/cheapest.h).
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/metrics/cheapest.h"
#include "support/errors.h"
#include "support/output_file.h"

namespace solverlab {

int command_cheapest(const Args& args) {
  Arguments a(args, "cheapest",
              {"solver", "target-error", "t-end", "set", "metric", "format", "out", "max-steps", "repeat"},
              {"force"});
  a.expect_positionals(1);
  const std::string format = a.choice("format", {"text", "json", "csv"});
  const std::string metric = a.choice("metric", {"final", "energy"});
  if (a.all("solver").empty())
    throw UsageError("cheapest: --solver is required (repeatable; see `solverlab list` for valid solvers)");
  if (!a.has("target-error")) throw UsageError("cheapest: --target-error E is required (E > 0)");
  std::vector<CheapestRequest> requests;
  for (const auto& solver : a.all("solver")) {
    CheapestRequest r;
    r.problem = a.positional(0, "PROBLEM (see `solverlab list`)");
    r.settings = a.all("set");
    r.solver = solver;
    r.t_end = a.number("t-end");
    r.target = a.number("target-error");
    r.metric = metric == "energy" ? CheapestMetric::energy : CheapestMetric::final_error;
    r.max_steps = a.integer("max-steps", r.max_steps, 1);
    r.repeat = int(a.integer("repeat", r.repeat, 1));
    validate(r);
    requests.push_back(r);
  }
  const std::string path = a.value("out").value_or("-");
  check_outputs("cheapest", {"--out"}, {path}, a.has("force"));
  OutputFile out(path);
  std::ostream& o = out.stream();
  if (format == "csv") o << cheapest_csv_header() << "\n";
  if (format == "text")
    o << "cheapest run per solver on " << requests.front().problem << " over T=" << *a.value("t-end")
      << " to " << (metric == "energy" ? "max_rel_energy_error" : "final_error")
      << " <= " << *a.value("target-error") << "\n";
  for (const auto& r : requests) {
    const Cheapest c = cheapest(r);
    o << (format == "json" ? cheapest_json(c) : format == "csv" ? cheapest_csv_row(c) : cheapest_text(c))
      << "\n" << std::flush;
  }
  out.commit();
  return 0;
}

}  // namespace solverlab
