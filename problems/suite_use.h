// How the suite runs a scene (issue 18). Each problem declares it in its own file, beside its
// parameters (ProblemEntry::suite), and every experiment takes its scenes from these
// declarations and names none: a scene registered with one line reaches every experiment that
// its declarations fit, the report and the summary. The class says which declarations a scene
// must make (tests/suite_use_test.cpp checks every registered scene against it).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace solverlab {

class Problem;

enum class SceneClass {
  test_equation,  // y' = lambda y: stability intervals only
  smooth,         // smooth and short: orders, work-precision, a phase portrait
  conservative,   // long-horizon conservative: also energy over many periods
  stiff,          // also stability against the stiffness
  contacts,       // bounces: the contact experiments
};
// "smooth and short", "long-horizon conservative", "stiff", "contacts", "test equation".
const char* scene_class_name(SceneClass c);

// A length of time: a count of the scene's natural periods (Problem::period()) or, for a
// scene without one or where a round time reads better, a time in its units.
struct Span {
  double periods = 0;
  double time = 0;
  double in_time(const Problem& p) const;
  std::string text(const Problem& p) const;  // "50 periods", "5 s"
};

// A step: a fraction of the natural period (period / per_period) or a time.
struct Step {
  double per_period = 0;
  double time = 0;
  double in_time(const Problem& p) const;
  std::string text(const Problem& p) const;  // "period/400", "0.01 s"
};

// A sweep of fixed steps for the order and cost experiments: the errors at the horizon run
// from about 1e-1 at dt_max down to round-off at dt_min.
struct StepSweep {
  Span horizon = {};
  double dt_min = 0, dt_max = 0;
  double dt_min_full = 0;    // the full run's finest step where it differs (0: dt_min)
  double newton_dt_min = 0;  // a floor for Newton-based solvers, for cost (0: none)
  // work-precision: an order-p solver sweeps from dt_max down to dt_max (dt_min/dt_max)^e with
  // e = min(1, order_scale/p): higher orders reach round-off at larger steps. INFINITY: every
  // order sweeps the whole range.
  double order_scale = 3;
};

// A long run at one step (energy): its horizons in the quick and the full suite.
struct LongRun {
  Step dt = {};
  Span quick = {}, full = {};
};

// Two coordinates of the state drawn against each other, one panel per solver.
struct Portrait {
  std::string a = {}, b = {};              // the coordinates' names (CSV columns)
  std::string a_label = {}, b_label = {};  // their axis labels
  Step dt = {};
  Span quick = {}, full = {};
  bool equal_scale = false;  // same unit on both axes: draw them at the same scale
  bool points = false;       // few steps a period: mark each one
  bool in_space = false;     // a path in space (a trajectory), not a phase portrait
  // The drawn coordinates of a state; empty: the state's first two components.
  std::function<std::pair<double, double>(const Problem&, const Eigen::VectorXd&)> coordinates = {};
};

// A chain of points in the plane (the state's positions as (x, y) pairs, anchored at the
// origin), drawn at a few instants per solver.
struct Snapshots {
  Step dt = {};
  double spacing = 0;  // time between instants
  int instants = 0;
};

// Configurations the stability experiment searches (each a list of "k=v" settings): a linear
// test scene (Problem::test_eigenvalue()) is drawn as bars per configuration, a sweep of a
// nonlinear one as the limit against its highest frequency.
struct StabilitySweep {
  std::vector<std::vector<std::string>> full;
  std::vector<std::vector<std::string>> quick = {};  // empty: the full list
};

struct SuiteUse {
  std::vector<std::string> settings = {};  // "k=v" over the defaults
  // A second use of the same problem needs a name for its tables and figures
  // ("convergence-rope-chain-stiff"); the problem's first use has none.
  std::string preset = {};
  SceneClass scene_class = SceneClass::smooth;
  std::string purpose = {};  // what the scene is for in the report: one sentence
  std::optional<StepSweep> convergence = {}, work_precision = {};
  std::optional<LongRun> energy = {};
  std::optional<Portrait> portrait = {};
  std::optional<Snapshots> snapshots = {};
  std::optional<StabilitySweep> stability = {};
};

// What a class requires a scene to declare; empty when it has all of it, else what is missing.
std::vector<std::string> missing_declarations(const SuiteUse& use);

}  // namespace solverlab
