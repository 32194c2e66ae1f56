#include "experiments/case_helpers.h"

#include "solvers/registry.h"
#include "support/errors.h"

namespace solverlab {

std::vector<std::string> solvers_for(const Problem& problem, SolverKind kind) {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) {
    auto solver = make_solver(e.name);
    if (kind == SolverKind::fixed_step && solver->is_adaptive()) continue;
    if (kind == SolverKind::adaptive && !solver->is_adaptive()) continue;
    try {
      check_fits(*solver, problem);
    } catch (const UsageError&) {
      continue;
    }
    names.push_back(e.name);
  }
  return names;
}

std::string solver_family(const std::string& spec) {
  return find_solver(spec.substr(0, spec.find(':'))).family;
}

std::string Scene::label() const {
  std::string s = problem;
  for (const auto& kv : settings) s += " " + kv;
  return s;
}

std::string Scene::id() const {
  std::string s = label();
  for (char& c : s)
    if (c == ' ') c = '_';
  return s;
}

std::string solver_style(const std::string& spec) {
  // 13 colours that stay distinct for colour-blind readers (Tol's muted + vibrant sets).
  static const char* colours[] = {"#332288", "#88CCEE", "#44AA99", "#117733", "#999933", "#DDCC77",
                                  "#CC6677", "#882255", "#AA4499", "#EE7733", "#0077BB", "#EE3377",
                                  "#000000"};
  const std::string name = spec.substr(0, spec.find(':'));
  const auto& registry = solver_registry();
  size_t index = 0, hand_written = 0;
  bool reference = false;
  for (size_t i = 0; i < registry.size(); ++i) {
    if (registry[i].family == "hand-written") ++hand_written;
    if (registry[i].name == name) {
      index = i;
      reference = registry[i].family != "hand-written";
    }
  }
  const size_t slot = reference ? index - hand_written : index;
  // Past 13 solvers of a family the colours repeat: the point type and dash then differ.
  return std::string("lc rgb '") + colours[slot % 13] + "' pt " +
         std::to_string(1 + (slot + slot / 13 * 5) % 14) +
         (slot >= 13 ? " dt 4" : reference ? " dt 2" : " dt 1");
}

std::string plot_per_value(const CsvTable& table, const std::string& column, const std::string& x,
                           const std::string& y, const std::string& style,
                           const std::vector<std::string>& titles) {
  const auto values = distinct(table, column);
  const int c = table.column(column) + 1;  // gnuplot columns count from 1
  std::string plot;
  for (size_t i = 0; i < values.size(); ++i) {
    const std::string title = i < titles.size() ? titles[i] : values[i];
    plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "data using " + x + ":(strcol(" +
            std::to_string(c) + ") eq " + gnuplot_quote(values[i]) + " ? " + y + " : NaN) with " +
            style + " lw 2 " + (column == "solver" ? solver_style(values[i]) + " " : std::string()) +
            "title " + gnuplot_quote(title);
  }
  return plot.empty() ? "plot NaN notitle" : plot;
}

}  // namespace solverlab
