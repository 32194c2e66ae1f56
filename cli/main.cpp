// solverlab: compare time integrators on the particle-systems course's scenes.
// Exit codes: 0 success; 2 bad input (one line on stderr, before any work starts);
// 3 a run stopped early on a numerical failure (its result is still written);
// 4 the suite or report finished but some figures could not be drawn (gnuplot missing or
// failing): data, scripts and report are written; 130 (128 + the signal) interrupted by
// SIGINT/SIGTERM/SIGHUP: temporaries removed, complete files kept (support/interrupt.h).
#include <gsl/gsl_errno.h>

#include <iostream>
#include <string>

#include "cli/commands.h"
#include "support/interrupt.h"
#include "support/errors.h"

namespace {

struct Command {
  const char* name;
  int (*run)(const solverlab::Args&);
  const char* usage;
};

const Command commands[] = {
    {"list", solverlab::command_list, "list                      problems and solvers, one per line"},
    {"describe", solverlab::command_describe,
     "describe PROBLEM [--set k=v]...  parameters, defaults, ranges, state layout, invariants"},
    {"run", solverlab::command_run,
     "run PROBLEM --solver SPEC (--dt H | --tol TOL) --t-end T [--set k=v]... [--every N]\n"
     "    [--out FILE|-] [--contacts FILE] [--force] [--last-step=shorten] [--max-steps N]\n"
     "    trajectory as CSV"},
    {"score", solverlab::command_score,
     "score PROBLEM --solver SPEC (--dt H | --tol TOL) --t-end T [--set k=v]... [--repeat N]\n"
     "    [--format json|csv] [--out FILE] [--force] [--last-step=shorten] [--max-steps N]\n"
     "    error, energy, cost and stability of each run, as JSON (--dt for fixed-step solvers,\n"
     "    --tol for adaptive ones)"},
    {"converge", solverlab::command_converge,
     "converge PROBLEM --solver SPEC (--dts LIST | --dt-range LO:HI:N) --t-end T [--set k=v]...\n"
     "    [--format text|json] [--max-steps N]   global error against dt and the fitted order"},
    {"cheapest", solverlab::command_cheapest,
     "cheapest PROBLEM --target-error E --solver SPEC [--solver SPEC]... --t-end T [--set k=v]...\n"
     "    [--metric final|energy] [--format text|json|csv] [--out FILE] [--force] [--max-steps N]\n"
     "    [--repeat N]   per solver, the largest dt or loosest tol meeting the target, and its cost"},
    {"stability", solverlab::command_stability,
     "stability PROBLEM --solver SPEC --t-end T [--set k=v]... [--format text|json]\n"
     "    largest stable dt"},
    {"suite", solverlab::command_suite,
     "suite [--quick] [--only EXPERIMENT,...] [--jobs N] [--shard I/N] --out DIR [--force]\n"
     "    every experiment, its data, figures and report"},
    {"claims", solverlab::command_claims,
     "claims [--only ID,...] [--format text|json|markdown] [--bench-results FILE]\n"
     "    the course's claims: expected and observed verdicts (exit 1 on a mismatch)"},
    {"report", solverlab::command_report,
     "report --from DIR [DIR...] [--out DIR [--force]]   the report again from a suite's CSVs (merges shards)"},
};

void usage(std::ostream& out) {
  out << "usage: solverlab COMMAND [ARGS]\n";
  for (const auto& c : commands) out << "  " << c.usage << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  gsl_set_error_handler_off();  // GSL's default handler aborts; every code is checked instead
  solverlab::remove_temporaries_on_interrupt();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "help") {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  solverlab::Args args(argv + 2, argv + argc);
  try {
    for (const auto& c : commands)
      if (name == c.name) return c.run(args);
    std::string valid;
    for (const auto& c : commands) valid += (valid.empty() ? "" : ", ") + std::string(c.name);
    throw solverlab::UsageError("unknown command '" + name + "'; valid: " + valid);
  } catch (const solverlab::UsageError& e) {
    std::cerr << "solverlab: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "solverlab: internal error: " << e.what() << "\n";
    return 1;
  }
}
