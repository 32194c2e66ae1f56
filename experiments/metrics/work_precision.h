// Work-precision arithmetic shared by the work-precision experiment, its report table and
// the report's summary: the cost at which a solver's sweep (dt or tolerance) first reaches
// a target error, interpolated log-log between two neighbouring sweep points, never
// extrapolated beyond the sweep. Between a point (c1, e1) above the target and the next
// dearer point (c2, e2) at or below it:
//   log c = log c1 + (log target - log e1) (log c2 - log c1) / (log e2 - log e1).
// When the cheapest point that reaches the target has no cheaper neighbour with a finite
// error above it (it is the first point of the sweep, or that neighbour failed), its own
// cost is returned and marked as an upper bound: the sweep does not say how much cheaper
// the solver could have been.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "support/csv.h"

namespace solverlab {

struct WorkPoint {
  std::string solver;
  std::optional<double> error;  // none: the run failed or blew up (never reaches a target)
  double cost = 0;              // f-evaluations, or seconds
};

struct TargetCost {
  std::string solver;
  double cost = 0;
  bool upper_bound = false;  // the cost of a sweep point, not an interpolated crossing
};

// The cost at which this solver's points (all of one solver, any order) first reach
// error <= target, by increasing cost; none when no point reaches it.
std::optional<TargetCost> cost_to_reach(const std::vector<WorkPoint>& points, double target);

// The solver of `rows` (several solvers) that reaches the target at the lowest cost; ties
// go to the solver listed first. None when no solver reaches it.
std::optional<TargetCost> cheapest_for_target(const std::vector<WorkPoint>& rows, double target);

// The points of a work-precision table ("work-precision-<problem>", or its timing table with
// cost_column "wall_seconds_min"). An error below the truth's floor (100 x its error bar,
// column below_truth_floor = 1) is raised to that floor: the measured value means only
// "at most about the floor", so a target is counted reached there conservatively.
std::vector<WorkPoint> work_points(const CsvTable& table, const std::string& cost_column = "f_evals");

// The truth's floor of a work-precision table (100 x its error bar; 0 for exact truths):
// targets below it cannot be measured.
double truth_floor(const CsvTable& table);

// "1230" or "<= 1230" (upper bound): 3 significant digits, costs from 10 up as integers.
std::string format_cost(const TargetCost& c);

}  // namespace solverlab
