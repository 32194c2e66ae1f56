#include "experiments/experiment.h"
#include "support/names.h"

#include <algorithm>
#include <stdexcept>


namespace solverlab {

#define SOLVERLAB_EXPERIMENT(function) Experiment function();
#include "experiments/experiment_list.inc"
#undef SOLVERLAB_EXPERIMENT

const std::vector<Experiment>& experiment_registry() {
  static const std::vector<Experiment> entries = {
#define SOLVERLAB_EXPERIMENT(function) function(),
#include "experiments/experiment_list.inc"
#undef SOLVERLAB_EXPERIMENT
  };
  return entries;
}

const Experiment& find_experiment(const std::string& name) {
  return find_by_name(experiment_registry(), name, "experiment");
}

std::string gnuplot_quote(const std::string& s) {
  if (s.find('\n') != std::string::npos) {  // lines: a double-quoted string, its escapes written out
    std::string r = "\"";
    for (char c : s) r += c == '\n' ? std::string("\\n") : c == '"' || c == '\\' ? std::string("\\") + c
                           : c == '`' ? std::string("'") : std::string(1, c);  // no command substitution
    return r + "\"";
  }
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("''") : std::string(1, c);
  return r + "'";
}

std::string gnuplot_column_is(int column, const std::string& value) {
  if (value.find_first_of(",\"\n\r") != std::string::npos)
    throw std::logic_error("a figure filters on a value with a comma or quote, which the CSV quotes "
                           "and gnuplot's strcol() cannot match: " + value);
  return "strcol(" + std::to_string(column) + ") eq " + gnuplot_quote(value);
}

std::vector<std::string> distinct(const CsvTable& table, const std::string& column) {
  std::vector<std::string> values;
  if (table.column(column) < 0) return values;
  for (const auto& row : table.records())
    if (std::find(values.begin(), values.end(), row.text(column)) == values.end())
      values.push_back(row.text(column));
  return values;
}

}  // namespace solverlab
