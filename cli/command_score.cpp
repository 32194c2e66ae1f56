// `solverlab score PROBLEM --solver SPEC (--dt H | --tol TOL) --t-end T [--set k=v]...
//  [--repeat N] [--format json|csv] [--out FILE] [--force] [--max-steps N] [--last-step=shorten]`
// One JSON object per line per run (JSON Lines), or CSV with a header. --solver, --dt
// and --tol may be repeated: each fixed-step solver runs at each --dt, each adaptive one at
// each --tol (and, when no fixed-step solver is given, at each --dt as its output interval). Fields: experiments/metrics/score.h.
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/metrics/score.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/output_file.h"

namespace solverlab {

int command_score(const Args& args) {
  Arguments a(args, "score",
              {"solver", "dt", "tol", "t-end", "set", "repeat", "format", "max-steps", "last-step", "out"},
              {"force"});
  a.expect_positionals(1);
  const std::string format = a.choice("format", {"json", "csv"});
  if (a.all("solver").empty()) throw UsageError("score: --solver is required");
  if (!a.has("dt") && !a.has("tol")) throw UsageError("score: give --dt H or --tol TOL");

  auto numbers = [&](const std::string& name) {
    std::vector<std::optional<double>> values;
    for (const auto& text : a.all(name)) {
      Arguments one({"--" + name, text}, "score", {name}, {});
      values.push_back(one.number(name));
    }
    if (values.empty()) values.push_back(std::nullopt);
    return values;
  };
  // --dt applies to the fixed-step solvers, --tol to the adaptive ones. With adaptive
  // solvers only, --dt is their output interval (each --dt with each --tol), as before.
  bool any_fixed = false, any_adaptive = false;
  for (const auto& solver : a.all("solver")) {
    const bool adaptive = make_solver(solver)->is_adaptive();
    any_fixed = any_fixed || !adaptive;
    any_adaptive = any_adaptive || adaptive;
  }
  if (a.has("tol") && !any_adaptive)
    throw UsageError("score: --tol applies to the adaptive solvers (odeint-dopri5, odeint-rkf78, gsl-rk8pd, "
                     "...) and none is given; for the fixed-step ones give --dt H, not --tol");
  const std::vector<std::optional<double>> no_value = {std::nullopt};
  // Every request is built and validated before the first run starts.
  std::vector<ScoreRequest> requests;
  for (const auto& solver : a.all("solver")) {
    const bool adaptive = make_solver(solver)->is_adaptive();
    if (!adaptive && !a.has("dt"))
      throw UsageError("score: " + make_solver(solver)->name() +
                       " is a fixed-step solver: give --dt H (--tol applies to the adaptive solvers)");
    for (auto dt : adaptive && any_fixed ? no_value : numbers("dt"))
      for (auto tol : adaptive ? numbers("tol") : no_value) {
        ScoreRequest r;
        r.problem = a.positional(0, "PROBLEM (see `solverlab list`)");
        r.settings = a.all("set");
        r.solver = solver;
        r.dt = dt.value_or(0);
        r.tol = tol;
        r.t_end = a.number("t-end");
        r.repeat = int(a.integer("repeat", 1, 1));
        r.max_steps = a.integer("max-steps", r.max_steps, 1);
        r.shorten_last_step = a.choice("last-step", {"exact", "shorten"}) == "shorten";
        validate(r);
        requests.push_back(r);
      }
  }
  const std::string path = a.value("out").value_or("-");
  check_outputs("score", {"--out"}, {path}, a.has("force"));
  OutputFile out(path);
  std::ostream& o = out.stream();
  if (format == "csv") o << score_csv_header() << "\n";
  for (const auto& r : requests) {
    const Score s = score(r);
    o << (format == "csv" ? score_csv_row(s) : score_json(s)) << "\n" << std::flush;
  }
  out.commit();
  return 0;
}

}  // namespace solverlab
