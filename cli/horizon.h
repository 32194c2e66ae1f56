// The horizon T of a command: `--t-end T`, or `--periods N` of the problem's natural
// period (problems/horizon.h, which plan files share). With --periods a fixed step is
// rounded to a whole number of steps of T, and the command says so on stderr.
#pragma once

#include <string>

#include "cli/arguments.h"
#include "problems/horizon.h"

namespace solverlab {

// Reads PROBLEM, --set, --t-end and --periods; exactly one of the last two is given.
Horizon horizon(const Arguments& a);
// dt as the run will take it (rounded_step), reported on stderr when it differs from dt.
double whole_step(const Horizon& h, double dt, const std::string& command);

}  // namespace solverlab
