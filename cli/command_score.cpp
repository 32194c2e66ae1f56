// `solverlab score PROBLEM --solver SPEC (--dt H | --tol TOL) --t-end T [--set k=v]...
//  [--repeat N] [--format json|csv] [--max-steps N] [--last-step=shorten]`
// One JSON object per line per run (JSON Lines), or CSV with a header. --solver, --dt
// and --tol may be repeated: every combination is one run. Fields: experiments/metrics/score.h.
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/metrics/score.h"
#include "support/errors.h"

namespace solverlab {

int command_score(const Args& args) {
  Arguments a(args, "score",
              {"solver", "dt", "tol", "t-end", "set", "repeat", "format", "max-steps", "last-step"}, {});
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
  // Every request is built and validated before the first run starts.
  std::vector<ScoreRequest> requests;
  for (const auto& solver : a.all("solver"))
    for (auto dt : numbers("dt"))
      for (auto tol : numbers("tol")) {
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
  if (format == "csv") std::cout << score_csv_header() << "\n";
  for (const auto& r : requests) {
    const Score s = score(r);
    std::cout << (format == "csv" ? score_csv_row(s) : score_json(s)) << "\n" << std::flush;
  }
  return 0;
}

}  // namespace solverlab
