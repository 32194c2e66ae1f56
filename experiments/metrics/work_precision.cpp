#include "experiments/metrics/work_precision.h"

#include <algorithm>
#include <cmath>

#include "support/format.h"

namespace solverlab {

std::optional<TargetCost> cost_to_reach(const std::vector<WorkPoint>& points, double target) {
  std::vector<WorkPoint> sorted = points;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const WorkPoint& a, const WorkPoint& b) { return a.cost < b.cost; });
  for (size_t i = 0; i < sorted.size(); ++i) {
    const WorkPoint& p = sorted[i];
    if (!p.error || !(*p.error <= target)) continue;
    TargetCost c{p.solver, p.cost, true};
    if (i > 0 && sorted[i - 1].error && *sorted[i - 1].error > target && *p.error > 0 &&
        sorted[i - 1].cost > 0 && p.cost > 0) {
      const WorkPoint& q = sorted[i - 1];  // above the target, cheaper
      const double slope = (std::log(p.cost) - std::log(q.cost)) /
                           (std::log(*p.error) - std::log(*q.error));
      c.cost = std::exp(std::log(q.cost) + (std::log(target) - std::log(*q.error)) * slope);
      c.upper_bound = false;
    }
    return c;
  }
  return std::nullopt;
}

std::optional<TargetCost> cheapest_for_target(const std::vector<WorkPoint>& rows, double target) {
  std::vector<std::string> solvers;
  for (const auto& r : rows)
    if (std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end())
      solvers.push_back(r.solver);
  std::optional<TargetCost> best;
  for (const auto& solver : solvers) {
    std::vector<WorkPoint> mine;
    for (const auto& r : rows)
      if (r.solver == solver) mine.push_back(r);
    const auto c = cost_to_reach(mine, target);
    if (c && (!best || c->cost < best->cost)) best = c;
  }
  return best;
}

std::vector<WorkPoint> work_points(const CsvTable& table, const std::string& cost_column) {
  const double floor = truth_floor(table);
  std::vector<WorkPoint> points;
  if (table.column("solver") < 0 || table.column("error") < 0 || table.column(cost_column) < 0)
    return points;  // not a work-precision table
  const bool flagged = table.column("below_truth_floor") >= 0;  // the timing tables have no flag
  for (const auto& row : table.records()) {
    if (row.text(cost_column) == missing_value) continue;
    WorkPoint p{row.text("solver"), std::nullopt, row.number(cost_column)};
    if (row.text("error") != missing_value) {
      p.error = row.number("error");
      if (flagged && row.text("below_truth_floor") == "1") p.error = std::max(*p.error, floor);
    }
    points.push_back(p);
  }
  return points;
}

double truth_floor(const CsvTable& table) {
  double floor = 0;
  if (table.column("reference_error_bar") >= 0)  // the timing tables have no truth column
    for (const auto& row : table.records())
      if (row.text("reference_error_bar") != missing_value)
        floor = std::max(floor, 100 * row.number("reference_error_bar"));
  return floor;
}

std::string format_cost(const TargetCost& c) {
  std::string text;
  if (c.cost >= 10) {  // f-evaluations: an integer with at most 3 significant digits
    const double unit = std::max(1.0, std::pow(10.0, std::floor(std::log10(c.cost)) - 2));
    text = format_fixed(std::round(c.cost / unit) * unit, 0);
  } else {
    text = format_significant(c.cost, 3);
  }
  return (c.upper_bound ? "<= " : "") + text;
}

}  // namespace solverlab
