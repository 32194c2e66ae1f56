// The subcommands of `solverlab`, one file each (cli/command_*.cpp): `define_X` declares
// the command's positionals, options, defaults and examples to CLI11, `command_X` runs it
// on the parsed arguments and returns the exit code. Bad input throws UsageError, which
// main() turns into one line on stderr and exit code 2.
#pragma once

#include "cli/arguments.h"
#include "cli/command_line.h"
#include "support/progress.h"

namespace solverlab {

#define SOLVERLAB_COMMAND(name)      \
  void define_##name(CLI::App& c);   \
  int command_##name(const Arguments& a);
SOLVERLAB_COMMAND(list)
SOLVERLAB_COMMAND(describe)
SOLVERLAB_COMMAND(run)
SOLVERLAB_COMMAND(score)
SOLVERLAB_COMMAND(converge)
SOLVERLAB_COMMAND(cheapest)
SOLVERLAB_COMMAND(stability)
SOLVERLAB_COMMAND(suite)
SOLVERLAB_COMMAND(report)
SOLVERLAB_COMMAND(claims)
SOLVERLAB_COMMAND(animate)
SOLVERLAB_COMMAND(check)
SOLVERLAB_COMMAND(lab)
#undef SOLVERLAB_COMMAND

// A single command's live progress line on stderr (support/progress.h): on a terminal,
// unless --quiet (add_quiet), and only once its work has taken command_progress_delay.
// allowed: false where the command's own output would interleave with it on the terminal.
inline ProgressLine command_progress(const Arguments& a, const std::string& label, bool allowed = true) {
  return ProgressLine(label, 0, allowed && stderr_is_terminal() && !a.has("quiet"), command_progress_delay);
}

// The most --repeat takes (score, cheapest): a median of this many timings is as steady as
// timing gets; more only makes the wait long.
inline constexpr long max_repeat = 1000;

// Exit code of a run that stopped early on a numerical failure (blow-up, Newton).
inline constexpr int exit_numerical_failure = 3;

}  // namespace solverlab
