// How the suite runs each scene: one file per scene in experiments/scene_uses/, named after
// the scene's file in problems/, listed in experiments/scene_uses/scene_use_list.inc. A scene
// says what it is (problems/problem.h: its physics, period, invariants, exact solution); what
// the suite does with it (its class, horizons, steps, the demonstrations it is in) is
// declared here, above problems/, and every experiment takes its scenes from these
// declarations and names none.
#pragma once

#include <string>
#include <vector>

#include "experiments/suite_use.h"

namespace solverlab {

struct SceneUses {
  std::string problem;  // the registered problem's name
  // One entry per configuration; none, and no experiment runs the problem.
  std::vector<SuiteUse> uses;
};

// The uses declared for a problem (compiled in or registered), empty when none are.
const std::vector<SuiteUse>& suite_uses(const std::string& problem);
// Declares the uses of a problem added at run time (register_problem, problems/registry.h):
// the run-time twin of a line in scene_use_list.inc. Throws std::invalid_argument naming the
// problem when it is not registered or already has uses. Register before running anything:
// registration is not synchronised with lookups from the suite's worker threads.
void register_suite_uses(SceneUses uses);

}  // namespace solverlab
