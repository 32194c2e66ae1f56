#include "reports/summary.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

namespace solverlab {

namespace {

// Column values of a table, keyed by (scene, solver).
using Keyed = std::map<std::pair<std::string, std::string>, std::string>;

Keyed keyed(const Tables& tables, const std::string& prefix, const std::string& scene_column,
            const std::string& value_column) {
  Keyed out;
  for (const auto& [name, table] : tables) {
    if (name.rfind(prefix, 0) != 0) continue;
    const int s = table.column(scene_column), so = table.column("solver"), v = table.column(value_column);
    if (s < 0 || so < 0 || v < 0) continue;
    for (const auto& row : table.rows) out[{row[size_t(s)], row[size_t(so)]}] = row[size_t(v)];
  }
  return out;
}

std::string shorten(const std::string& number) {
  if (number.empty() || number == missing_value) return number;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", std::stod(number));
  return buffer;
}

}  // namespace

std::vector<ReportTable> summary_tables(const Tables& tables) {
  const Keyed order = keyed(tables, "convergence-", "scene", "fitted_order");
  std::map<std::string, std::vector<std::string>> solvers_per_scene;
  for (const auto& [key, value] : order) {
    auto& list = solvers_per_scene[key.first];
    if (std::find(list.begin(), list.end(), key.second) == list.end()) list.push_back(key.second);
  }
  std::vector<ReportTable> out;
  for (const auto& [scene, solvers] : solvers_per_scene) {
    ReportTable t;
    t.title = "Summary: " + scene;
    t.caption = "Per solver: the order fitted in the convergence experiment (n/a: no asymptotic "
                "window in the step sizes swept).";
    t.header = {"solver", "observed order"};
    for (const auto& solver : solvers) {
      const std::string o = order.at({scene, solver});
      t.rows.push_back({solver, o == missing_value ? "n/a" : shorten(o)});
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace solverlab
