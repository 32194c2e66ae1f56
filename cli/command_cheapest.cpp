// `solverlab cheapest PROBLEM --target-error E --solver A [--solver B ...] --t-end T
//  [--set k=v]... [--metric final|energy] [--format text|json|csv] [--out FILE] [--force]
//  [--max-steps N] [--repeat N]`: per solver, the cheapest run meeting the target (the
// largest dt that is a whole number of steps of T, or the loosest tol), with its cost and
// the neighbouring run that misses the target (experiments/metrics/cheapest.h). Progress
// (a terminal, after 2 s): solvers done of those given, with the current search's run
// (a search's length is not known ahead, so the ETA comes from the solvers finished).
#include <iostream>

#include <algorithm>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "support/format.h"
#include "cli/horizon.h"
#include "experiments/metrics/cheapest.h"
#include "support/errors.h"
#include "support/output_file.h"

namespace solverlab {

void define_cheapest(CLI::App& c) {
  add_problem(c);
  add_required(c, "--target-error", "E", "the error to reach (> 0)");
  add_repeatable(c, "--solver", "SPEC", "a solver, NAME[:option=value,...] (`solverlab list`)", true);
  add_t_end(c);
  add_settings(c);
  add_choice(c, "--metric", {"final", "energy"},
             "final: the error of the state at T; energy: the largest relative energy error");
  add_choice(c, "--format", {"text", "json", "csv"}, "how the answer is written");
  add_output(c, "the answer");
  add_max_steps(c);
  add_option(c, "--repeat", "N", "time the answer's run N times and report the median wall time",
             std::to_string(CheapestRequest{}.repeat));
  add_quiet(c);
  add_examples(c, {"solverlab cheapest spring-pendulum --target-error 1e-6 --solver rk4 --solver odeint-dopri5 --t-end 10",
                   "solverlab cheapest kepler --target-error 1e-3 --metric energy --solver velocity-verlet --solver rk4 --periods 10",
                   "solverlab cheapest harmonic --target-error 1e-8 --solver rk4 --t-end 10 --format json"});
}

int command_cheapest(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json", "csv"});
  const std::string metric = a.choice("metric", {"final", "energy"});
  std::vector<CheapestRequest> requests;
  const Horizon h = horizon(a);
  for (const auto& solver : a.all("solver")) {
    CheapestRequest r;
    r.problem = a.required("PROBLEM");
    r.settings = a.all("set");
    r.solver = solver;
    r.t_end = h.t_end;  // its dts are whole numbers of steps of T
    r.target = a.number("target-error");
    r.metric = metric == "energy" ? CheapestMetric::energy : CheapestMetric::final_error;
    r.max_steps = a.integer("max-steps", r.max_steps, 1);
    r.repeat = int(a.integer("repeat", r.repeat, 1, max_repeat));
    validate(r);
    requests.push_back(r);
  }
  const std::string path = a.value("out").value_or("-");
  check_outputs("cheapest", {"--out"}, {path}, a.has("force"));
  OutputFile out(path);
  std::ostream& o = out.stream();
  if (format == "csv") o << cheapest_csv_header() << "\n";
  if (format == "text")
    o << "cheapest run per solver on " << requests.front().problem << " over T=" << format_significant(h.t_end, 4)
      << " to " << (metric == "energy" ? "max_rel_energy_error" : "final_error")
      << " <= " << *a.value("target-error") << "\n";
  ProgressLine progress = command_progress(a, "cheapest");
  const long solvers = long(requests.size());
  long done = 0, runs_done = 0;  // solvers finished, and the runs they took
  ProgressReport report;
  // Counted in runs, so the line moves within a solver's search: each solver still to come
  // is expected to take as many runs as the finished ones did on average (the first, as
  // many as it has taken so far).
  if (progress.live())
    report = [&](long runs, long, const std::string& doing) {
      const long mean = done > 0 ? (runs_done + done - 1) / done : runs + 1;
      const long total = runs_done + std::max(mean, runs + 1) + mean * (solvers - done - 1);
      progress.update(runs_done + runs, total,
                      "solver " + std::to_string(done + 1) + "/" + std::to_string(solvers) + ", " +
                          requests[size_t(done)].solver + ": run " + std::to_string(runs + 1) + ", " + doing);
    };
  for (const auto& r : requests) {
    const Cheapest c = cheapest(r, report);
    progress.clear();  // the answer's line, on a terminal, starts at the margin
    // The text is for a person: 4 significant digits (csv and json keep every digit).
    o << (format == "json" ? cheapest_json(c) : format == "csv" ? cheapest_csv_row(c) : round_numbers_in(cheapest_text(c), 4))
      << "\n" << std::flush;
    runs_done += c.runs + 1;  // its probes and the timed answer
    ++done;
    progress.update(runs_done, runs_done + (runs_done / done) * (solvers - done), r.solver);
  }
  progress.finish();
  out.commit();
  return 0;
}

}  // namespace solverlab
