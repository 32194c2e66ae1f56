// The guide's targets and the searches that answer them (experiments/guide_experiment.cpp;
// the report's "Which solver for which scene", reports/guide.h, reads the table).
#pragma once

#include <string>
#include <vector>

#include "experiments/suite_use.h"

namespace solverlab {

enum class TargetKind { error, energy, step, contact };

struct GuideTarget {
  TargetKind kind;
  double bound;
  std::string text() const;  // "error <= 1e-06 at T"
};

// The targets of a class, as the guide asks them.
std::vector<GuideTarget> guide_targets(SceneClass c);

// The guide experiment's table of a scene: "guide-<table_name>" (Scene::table_name).
inline const char* guide_table_prefix = "guide-";

// The pruning rule (guide_experiment.cpp): each search's step budget is what one run may take
// in guide_run_seconds (quick: guide_run_seconds_quick), from the seconds a step of a probe run
// took: guide_probe_steps steps (fixed-step) or tol = the target (adaptive).
inline constexpr long guide_probe_steps = 256;
inline constexpr double guide_run_seconds = 5e-3, guide_run_seconds_quick = 1e-3;
// Timed repeats of each answer, in one process (their median ranks; min..max is the band).
inline constexpr int guide_repeats = 5;

// The pruning rule in one sentence, for the report.
std::string guide_pruning_rule();

}  // namespace solverlab
