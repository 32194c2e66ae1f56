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

std::vector<std::string> distinct(const CsvTable& table, const std::string& column) {
  std::vector<std::string> values;
  if (table.column(column) < 0) return values;
  for (const auto& row : table.records())
    if (std::find(values.begin(), values.end(), row.text(column)) == values.end())
      values.push_back(row.text(column));
  return values;
}

}  // namespace solverlab
