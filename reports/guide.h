// The computed guide, "Which solver for which scene" (issue 15, item 3): per scene class
// (problems/suite_use.h), per target, the cheapest solver that met the target in the suite's
// own tables, hand-written and library side by side, with its cost and one generated sentence
// of why. Nothing in it is written by hand: a change in the data changes the guide.
//
// Targets, and the runs that can meet them:
//   error E  — work-precision runs: error at the horizon <= E (an error under the truth's floor
//              counts as the floor, as in the summary); cost: the run's f-evaluations, wall time
//              from the timing table (median of repeats).
//   energy B — the energy experiment's long run at its one step: the largest relative energy
//              error over the run <= B, run not failed; cost: its f-evaluations.
//   step S   — the stability experiment on the scene's stiffest configuration: stable at
//              omega_max dt >= S; cost: f-evaluations per step (median over the solver's
//              work-precision runs on the same problem).
//   contact C — "<problem>-bounces" runs: every impact time within C of the exact law; cost:
//              the run's f-evaluations.
// Every solver's cheapest meeting run is a candidate; the cheapest candidate (fewest
// f-evaluations; ties: less wall time, then registry order) of each family group is chosen. A
// run that failed, blew up or missed the target is never a candidate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "problems/suite_use.h"

namespace solverlab {

enum class TargetKind { error, energy, step, contact };

struct GuideTarget {
  TargetKind kind;
  double bound;
  std::string text() const;  // "error <= 1e-06 at the horizon"
};

// The targets of a class, as the guide asks them.
std::vector<GuideTarget> guide_targets(SceneClass c);

// One solver's cheapest run that met a target (or, for `best_miss`, came closest).
struct GuideRun {
  std::string solver, family;
  std::string setting;               // "dt=0.01", "tol=1e-08", "contact=event dt=0.001"
  double achieved = 0;               // the error, energy error, omega_max dt or impact error reached
  double cost = 0;                   // f-evaluations (per step for a step target)
  std::optional<double> wall = {};   // seconds, where measured
  std::string why = {};              // what the data and the solver's properties say
};

struct GuideChoice {
  SceneClass scene_class;
  GuideTarget target;
  std::string scene;                       // "kepler", "rope-chain masses=10"
  std::optional<GuideRun> hand = {}, library = {};  // the cheapest that met it, per group
  std::optional<GuideRun> hand_best_miss = {}, library_best_miss = {};  // none met it: the closest
  int candidates = 0, met = 0;             // solvers that ran, and that met the target
  std::string why = {};                    // one generated sentence about the cheaper choice
};

// Every (class, target, scene) the tables hold evidence for, in class then scene order.
std::vector<GuideChoice> guide_choices(const Tables& tables);

// The guide as report tables: one per class that has a choice.
std::vector<ReportTable> guide_tables(const Tables& tables);

}  // namespace solverlab
