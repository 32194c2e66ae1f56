// The stiffness experiment's arithmetic (experiments/stiffness_experiment.cpp), apart so that
// tests/stiffness_experiment_test.cpp can check it on costs worked out by hand.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace solverlab {

// One value of the swept parameter: the cheapest cost of each side that met the target
// (nullopt: no solver of that side met it).
struct SideCosts {
  double value = 0;
  std::optional<double> explicit_cost, implicit_cost;
  std::string explicit_solver, implicit_solver;
};

// The cheapest explicit and the cheapest implicit run that met the target at each value of
// the parameter, from a stiffness table, by `cost` ("rhs_evals" or "wall_seconds_median").
std::vector<SideCosts> side_costs(const CsvTable& table, const std::string& cost);

// Where the cheapest implicit solver overtakes the cheapest explicit one: the first pair of
// neighbouring values where implicit/explicit goes from >= 1 to < 1, the crossing of that
// ratio with 1 interpolated linearly in log(value) and log(ratio). A value where no implicit
// run met the target counts as implicit dearer; when implicit wins just after one (or where
// the explicit side stops meeting the target) the crossing is that value. nullopt: it never does
// (or is cheaper from the first value on: then `from_start` is set).
struct Crossover {
  std::optional<double> value;
  bool from_start = false;  // implicit already cheaper at the smallest value
};
Crossover crossover(const std::vector<SideCosts>& sides);
// "K = 3.2e+03 (between 1e+03 and 1e+04)", "implicit cheaper from K = 100 on", "none up to K = 1e+06".
std::string crossover_text(const std::vector<SideCosts>& sides, const std::string& parameter);

// L-stability on the stiff scene (the stiffness experiment's second figure): a hand-written
// implicit solver at a step far past the fast modes' time scale, its fast-mode content measured
// as the second difference of the positions, |q_(n+1) - 2 q_n + q_(n-1)|_inf: the slow motion
// adds its acceleration times dt^2 (gravity's g dt^2, the floor), a mode rung by R = -1 adds 4
// times its amplitude. Per solver: that content at the first step, its largest value over the
// second half of the run, the floor, and |R(z)| at z -> -inf from its stability function
// (L-stable: 0; implicit midpoint's (1 + z/2)/(1 - z/2): 1).
struct Ringing {
  std::string solver;
  double first = 0, late = 0, floor = 0;  // late: the largest over t >= T/2
  double r_at_infinity = NAN;             // |R(-inf)|, evaluated at z = -1e12
  std::string failure = {};               // where the run stopped early, why
};
// Columns solver, t, jump, floor, r_at_infinity, failure.
std::vector<Ringing> ringing_of(const CsvTable& table);
// "damps the fast modes" when the late content is within ringing_margin x the floor, else
// "keeps them ringing": the measured verdict, read against |R(-inf)| in the caption.
inline constexpr double ringing_margin = 2;
std::string ringing_verdict(const Ringing& r);

}  // namespace solverlab
