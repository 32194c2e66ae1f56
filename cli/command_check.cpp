// `solverlab check SOLVER [--format text|json] [--quick]`: every check the built-in solvers
// are held to, run on one solver (experiments/metrics/solver_check.h): each with its measured
// number, its expected value and PASS/FAIL, what the method behaves like, and what it shows
// without declaring it. Exit 0 when every declared property holds, 1 when one fails, 2 for
// bad input, so that a student's own CI can run it. --quick: a shorter Kepler run and coarser
// stability grids (the same checks). --out DIR: also the solver's card there
// (reports/check_card.h), refused over an earlier one without --force.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "support/format.h"
#include "experiments/metrics/check_card_tables.h"
#include "experiments/metrics/solver_check.h"
#include "reports/check_card.h"
#include "reports/report.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/output_file.h"

namespace solverlab {

void define_check(CLI::App& c) {
  add_required(c, "SOLVER", "SPEC", "a solver, NAME[:option=value,...] (`solverlab list`)");
  add_choice(c, "--format", {"text", "json"}, "how the result is written");
  add_switch(c, "--quick", "shorter runs and coarser grids (Kepler over 50 periods, not 1000)");
  add_option(c, "--out", "DIR", "also write the solver's card there: NAME.html, NAME.md, its stability region");
  add_switch(c, "--force", "overwrite an earlier card in --out");
  add_quiet(c);
  add_examples(c, {"solverlab check rk4", "solverlab check velocity-verlet --quick",
                   "solverlab check backwind-euler:iterations=1 --format json",
                   "solverlab check euler --quick --out cards"});
}

namespace {

// The card's folder exists (created when missing) and holds none of its files, unless
// --force; checked, like every output, before any work.
void prepare_card_folder(const std::string& dir, const std::string& spec, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError("check: --out '" + dir + "' is a file; give a folder for the card");
  const std::vector<std::string> paths = check_card_paths(dir, spec);
  for (const auto& path : paths) {
    const fs::path folder = fs::path(path).parent_path();
    fs::create_directories(folder, ec);
    if (ec || !fs::is_directory(folder) || ::access(folder.c_str(), W_OK) != 0)
      throw UsageError("check: cannot create or write the --out folder '" + folder.string() + "'");
  }
  check_outputs("check", std::vector<std::string>(paths.size(), "--out"), paths, force);
}

}  // namespace

int command_check(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json"});
  const std::string spec = a.required("SOLVER");
  make_solver(spec);  // bad input (an unknown solver or option) before any work
  const auto out = a.value("out");
  if (out) prepare_card_folder(*out, spec, a.has("force"));
  ProgressLine progress = command_progress(a, "check " + spec);
  const SolverCheck result = check_solver(spec, a.has("quick"));
  progress.finish();
  std::cout << (format == "json" ? solver_check_json(result) + "\n" : round_numbers_in(solver_check_text(result), 4));
  if (out) {
    const CheckCardResult card = write_check_card(*out, result, check_card_tables(result));
    std::cerr << "card: " << card.html << ", " << card.markdown << "\n";
    if (!card.figure_error.empty()) std::cerr << "solverlab: " << card.figure_error << "\n";
    if (result.passed() && !card.figure_error.empty()) return exit_figures_missing;
  }
  return result.passed() ? 0 : 1;
}

}  // namespace solverlab
