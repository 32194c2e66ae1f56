// The subcommands of `solverlab`, one file each (experiments/command_*.cpp). Each takes
// the arguments after its name and returns the process exit code; bad input throws
// UsageError, which main() turns into one line on stderr and exit code 2.
#pragma once

#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

using Args = std::vector<std::string>;

int command_list(const Args& args);
int command_describe(const Args& args);
int command_run(const Args& args);
int command_score(const Args& args);
int command_converge(const Args& args);
int command_cheapest(const Args& args);
int command_stability(const Args& args);
int command_suite(const Args& args);
int command_report(const Args& args);
int command_claims(const Args& args);

// Exit code of a run that stopped early on a numerical failure (blow-up, Newton).
inline constexpr int exit_numerical_failure = 3;

}  // namespace solverlab
