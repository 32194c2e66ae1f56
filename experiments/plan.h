// Plans (`solverlab suite --plan FILE.json`): a user's own experiment, described in a JSON
// file and run through the suite's machinery (jobs, shards, manifest, report) without
// recompiling. read_plan() checks every key before any work starts: an unknown key,
// problem, solver, figure or parameter, or a value out of range, is a UsageError naming the
// file, the key path (`cases[0].set.eccentricity`) and the valid choices. plan_experiments()
// turns each case into one Experiment (experiments/plan_experiment.cpp). The format is in
// the README ("Your own experiment: plans").
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "problems/horizon.h"

namespace solverlab {

// The figures a case can ask for, in the order they are drawn.
const std::vector<std::string>& plan_figure_kinds();

struct PlanCase {
  std::string problem;
  std::vector<std::string> settings;  // "name=value", in the file's order
  Horizon horizon;                    // t_end, or periods of the problem's natural period
  std::vector<std::string> solvers;   // specs, NAME[:option=value,...]
  std::vector<double> dts;            // for the fixed-step solvers, rounded to whole steps of T
  std::vector<double> given_dts;      // as written in the file
  std::vector<double> tols;           // for the adaptive ones (rtol = atol)
  std::vector<std::string> figures;   // of plan_figure_kinds()
};

struct Plan {
  std::string title;
  std::vector<PlanCase> cases;
};

// Reads and checks the plan; throws UsageError "<file>: <key path>: <what>; valid: ...".
Plan read_plan(const std::string& path);
// One experiment per case, named case1, case2, ... (its folder in the report).
std::vector<Experiment> plan_experiments(const Plan& plan);

}  // namespace solverlab
