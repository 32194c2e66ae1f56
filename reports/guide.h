// The computed guide, "Which solver for which scene": per scene class (experiments/suite_use.h),
// per target, the solver the user pays least for, hand-written and library side by side, with
// its cost and one generated sentence of why. Nothing in it is written by hand: a change in
// the data changes the guide.
//
// Targets, and the runs that can meet them:
//   error E  — the guide experiment's `cheapest` searches (experiments/guide_experiment.h):
//              the fewest steps (or loosest tolerance) whose error at T is <= E, shown minimal
//              by its neighbour; one number per (scene, solver, target) in the whole report.
//   energy B — the same search on the largest relative energy error over T; a candidate only
//              when the energy experiment classifies the method's energy as BOUNDED on that
//              scene (a drifting one meets B at T only, and the row says so).
//   step S   — the stability experiment on the scene's stiffest configuration: stable at
//              omega_max dt >= S; cost: f-evaluations per step (median over the solver's
//              work-precision runs on the same problem).
//   contact C — "<problem>-bounces" runs: every impact time within C of the exact law; cost:
//              the run's f-evaluations.
// Ranking. Error and energy rows rank by what the user pays: the median wall time of the
// answer's guide_repeats timed runs in one process; every solver whose min..max range of those
// runs overlaps the fastest's is a tie, listed with it (the search's own resolution, one step
// or a tolerance factor 2^(1/16), is far finer). Step and contact rows, whose experiments do not
// time their runs, rank by f-evaluations; equal counts are a tie. A run that failed, blew up,
// missed the target or was pruned is never a candidate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "experiments/guide_experiment.h"
#include "experiments/scene_uses.h"

namespace solverlab {

// One solver's answer that met a target (or, for `best_miss`, came closest).
struct GuideRun {
  std::string solver, family;
  std::string setting;               // "dt=0.01", "tol=1e-08", "contact=event dt=0.001"
  double achieved = 0;               // the error, energy error, omega_max dt or impact error reached
  double cost = 0;                   // f-evaluations (per step for a step target)
  std::optional<double> wall = {};   // median seconds, where timed
  std::optional<double> wall_min = {}, wall_max = {};  // the range of the timed runs
  std::optional<long> jac_evals = {}, factorisations = {};  // nullopt: not known
  std::string energy_class = {};     // an energy row: the energy experiment's class
  std::string why = {};              // what the data and the solver's properties say
};

struct GuideChoice {
  SceneClass scene_class;
  GuideTarget target;
  std::string scene;                       // "kepler", "rope-chain masses=10"
  std::string horizon = {};                // "T = 31.4" (a step row: "2000 steps")
  std::optional<GuideRun> hand = {}, library = {};  // the group's pick
  std::vector<std::string> hand_ties = {}, library_ties = {};  // tied with the group's pick
  std::optional<GuideRun> hand_best_miss = {}, library_best_miss = {};  // none met it: the closest
  std::optional<GuideRun> pick = {};       // the faster (cheaper) of hand and library
  std::vector<std::string> ties = {};      // every other solver tied with the pick
  std::optional<GuideRun> runner_up = {};  // the fastest candidate outside the tie
  std::string fewest_f_evals = {};         // the candidate with the fewest f-evaluations
  bool by_wall = false;                    // ranked by wall time (else f-evaluations)
  int candidates = 0, met = 0;             // solvers that ran, and that met the target
  std::vector<std::string> drifting = {};  // an energy row: met B at T but not BOUNDED ("rk4 (LOSS)")
  std::vector<std::string> pruned = {};    // searches not run (the guide experiment's budget)
  std::string why = {};                    // one generated sentence about the pick
};

// Every (class, target, scene) the tables hold evidence for, in class then scene order.
std::vector<GuideChoice> guide_choices(const Tables& tables);

// Rows ranked by f-evaluations (step and contact rows): counts within this factor of each other
// are a tie. Their settings come on a coarse grid (two step sizes, tolerances a decade apart,
// the stability search's steps), which does not resolve a smaller difference in cost.
inline constexpr double guide_cost_tie_factor = 1.1;

// Whether two runs are within the tie band: timed runs, each other's measured min..max range;
// counted ones, guide_cost_tie_factor.
bool guide_tied(const GuideRun& a, const GuideRun& b, bool by_wall);

// The criterion, one generated sentence (the guide's caption, the README's paragraph).
std::string guide_criterion();

// The report's paragraph on how the guide decides: the criterion, the pruning rule, and what
// the rule did in this run (rows, ties, rows where the fewest f-evaluations lost), counted from
// `tables`.
std::string guide_decision_paragraph(const Tables& tables);

// The guide as report tables: one per class that has a choice.
std::vector<ReportTable> guide_tables(const Tables& tables);

}  // namespace solverlab
