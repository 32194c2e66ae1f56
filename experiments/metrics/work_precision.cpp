#include "experiments/metrics/work_precision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  const int solver = table.column("solver"), error = table.column("error"),
            cost = table.column(cost_column), below = table.column("below_truth_floor");
  const double floor = truth_floor(table);
  std::vector<WorkPoint> points;
  if (solver < 0 || error < 0 || cost < 0) return points;
  for (const auto& row : table.rows) {
    WorkPoint p{row[size_t(solver)], std::nullopt, 0};
    if (row[size_t(cost)] == missing_value) continue;
    p.cost = std::stod(row[size_t(cost)]);
    if (row[size_t(error)] != missing_value) {
      p.error = std::stod(row[size_t(error)]);
      if (below >= 0 && row[size_t(below)] == "1") p.error = std::max(*p.error, floor);
    }
    points.push_back(p);
  }
  return points;
}

double truth_floor(const CsvTable& table) {
  const int bar = table.column("reference_error_bar");
  double floor = 0;
  if (bar >= 0)
    for (const auto& row : table.rows)
      if (row[size_t(bar)] != missing_value) floor = std::max(floor, 100 * std::stod(row[size_t(bar)]));
  return floor;
}

std::string format_cost(const TargetCost& c) {
  char text[32];
  if (c.cost >= 10) {  // f-evaluations: an integer with at most 3 significant digits
    const double unit = std::max(1.0, std::pow(10.0, std::floor(std::log10(c.cost)) - 2));
    std::snprintf(text, sizeof text, "%.0f", std::round(c.cost / unit) * unit);
  } else {
    std::snprintf(text, sizeof text, "%.3g", c.cost);
  }
  return (c.upper_bound ? "<= " : "") + std::string(text);
}

}  // namespace solverlab
