// The stiffness experiment's arithmetic (experiments/stiffness_experiment.cpp), apart so that
// tests/stiffness_experiment_test.cpp can check it on costs worked out by hand.
#pragma once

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

}  // namespace solverlab
