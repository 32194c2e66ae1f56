// `solverlab claims [--only ID,...] [--format text|json|markdown] [--bench-results FILE]
//  [--substitute OLD=NEW]...`:
// runs the course's claims (experiments/claims/), prints for each its expected and
// observed verdict and the figures that decided it; exit 0 when every observed verdict
// is the expected one, 1 otherwise (a timing claim without --bench-results is NOT
// DECIDED, which is no failure), 2 on bad input. --substitute (with --only) reruns a claim
// with one of its solvers replaced: a counterexample run, with no expectation to meet.
#include <fstream>
#include <iostream>

#include "cli/arguments.h"
#include "experiments/claims/bench_json.h"
#include "experiments/claims/claims_report.h"
#include "cli/commands.h"
#include "support/errors.h"

namespace solverlab {

void define_claims(CLI::App& c) {
  add_option(c, "--only", "ID,...", "run only these claims (comma-separated ids)");
  add_choice(c, "--format", {"text", "json", "markdown"}, "how the verdicts are written");
  add_option(c, "--bench-results", "FILE",
             "Google Benchmark JSON (scripts/bench.sh writes it), to decide the timing claims");
  add_repeatable(c, "--substitute", "OLD=NEW", "with --only: run the claim with solver OLD replaced by NEW");
  add_examples(c, {"solverlab claims", "solverlab claims --only euler-adds-energy --format json",
                   "solverlab claims --only euler-adds-energy --substitute euler=implicit-euler"});
}

int command_claims(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json", "markdown"});
  ClaimContext context;
  context.bench_results = a.value("bench-results");
  if (context.bench_results && !std::ifstream(*context.bench_results))
    throw UsageError("claims: cannot read --bench-results '" + *context.bench_results + "'");
  if (context.bench_results) read_benchmark_json(*context.bench_results);  // malformed: exit 2 now
  const auto selected = select_claims(a.value("only").value_or(""));
  // Checked before any claim runs.
  context.substitutions = parse_substitutions(a.all("substitute"), a.has("only") ? selected : std::vector<const Claim*>{});
  const auto results = run_claims(selected, context);
  std::cout << (format == "json" ? claims_json(results) + "\n"
                : format == "markdown" ? claims_markdown(results)
                                       : claims_text(results));
  return claims_exit_code(results);
}

}  // namespace solverlab
