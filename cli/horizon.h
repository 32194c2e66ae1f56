// The horizon T of a command: `--t-end T`, or `--periods N` of the problem's natural
// period (Problem::period: harmonic, kepler without softening, spring-pendulum's swing,
// dahlquist on the imaginary axis). With --periods a fixed step is rounded to a whole
// number of steps of T, and the command says so on stderr.
#pragma once

#include <optional>
#include <string>

#include "cli/arguments.h"

namespace solverlab {

struct Horizon {
  double t_end = 0;
  std::optional<double> periods;  // N, when given as --periods N
  double period = 0;              // the problem's, with --periods
};

// Reads PROBLEM, --set, --t-end and --periods; exactly one of the last two is given.
Horizon horizon(const Arguments& a);
// dt as the run will take it: unchanged with --t-end; with --periods, T / round(T / dt),
// reported on stderr when it differs from dt.
double whole_step(const Horizon& h, double dt, const std::string& command);

}  // namespace solverlab
