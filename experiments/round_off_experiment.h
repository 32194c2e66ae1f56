// The round-off experiment's reading of its table (experiments/round_off_experiment.cpp),
// apart so that the summary (reports/summary.cpp) states the same V as the figure's caption.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/metrics/round_off.h"

namespace solverlab {

// One solver's sweep of a round-off table and its V (experiments/metrics/round_off.h).
struct SolverV {
  std::string solver = {};
  int order = 0;
  double t_end = 0, state_scale = 1;
  std::vector<double> dts = {}, errors = {};  // dts decreasing; NaN where the run failed
  VShape v = {};
  std::optional<double> predicted_dt = {};  // dt* from the fitted truncation constant, when there is one
};

// Per solver, in the table's order.
std::vector<SolverV> solver_vs(const CsvTable& table);

}  // namespace solverlab
