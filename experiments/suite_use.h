// How the suite runs a scene: its class and the configurations of the experiments it is in.
// Each scene's declarations are in its own file, experiments/scene_uses/<scene>.cpp
// (experiments/scene_uses.h), and every experiment takes its scenes from them and names none:
// a scene registered with a line in problems/problem_list.inc and one in
// experiments/scene_uses/scene_use_list.inc reaches every experiment its declarations fit, the
// report and the summary. The class says which declarations a scene must make
// (missing_declarations; tests/scene_declarations_test.cpp checks every registered scene).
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
  extreme,        // a scene pushed to the edge of its range (an eccentric orbit): work-precision only
};
// "smooth and short", "long-horizon conservative", "stiff", "contacts", "test equation",
// "extreme setting".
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
  double newton_dt_min = 0;  // a floor for Newton-based solvers, for cost (0: none); both sweeps honour it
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

// ---- The course demonstrations: experiments about a method (or a contact rule), run on every
// scene that declares them. Names of solvers here are the ones a lecture contrasts on the scene.

// An animation (experiments/animation.h): the scene under several solvers, one panel each.
struct AnimationUse {
  std::vector<std::string> solvers = {};  // one panel each; empty: the course's headline ones (showcase_solvers(1), experiments/case_helpers.h)
  // Each solver once per variant (extra "k=v" settings, e.g. {"contact=course"}, {"contact=event"}),
  // the variant's value in its panel's title; empty: once.
  std::vector<std::vector<std::string>> variants = {};
  std::vector<std::string> settings = {};  // over the use's
  Step dt = {};
  Span span = {};
  int columns = 3;
};

// verlet-start: position Verlet's start (solvers/position_verlet.cpp) on a scene with an exact
// solution: its error against time over `trace` at `dt`, and its convergence over `converge`.
struct StartStudy {
  // The configurations run, each a table suffix and settings over the use's ("rest", {"v0=0"});
  // empty: the use itself, its table name alone.
  std::vector<std::pair<std::string, std::vector<std::string>>> variants = {};
  Step dt = {};
  Span trace = {}, converge = {};
  double dt_min = 0, dt_max = 0;  // the convergence sweep
};

// backwind-iterations: the global error at `horizon` against the number of corrections, at
// each of `dts` (decreasing).
struct IterationStudy {
  Span horizon = {};
  std::vector<double> dts = {};
};

// The along-track (phase) error of an orbit against time (experiments/metrics/phase_error.h):
// for each order, a symplectic and a non-symplectic one-step solver of that order (chosen from
// their declared properties) at `steps_per_period` steps a period.
struct PhaseErrorStudy {
  std::vector<std::pair<int, int>> order_steps = {};  // (order, steps per period)
  long periods_quick = 0, periods_full = 0;
  int samples = 0;  // points a curve
};

// The bounce experiments (experiments/bounces_experiment.cpp, the trajectories' apex
// panels): impacts against the exact law of a ball dropped from rest.
struct BounceStudy {
  std::vector<std::string> settings = {};  // over the use's (e.g. no drag, no sideways speed)
  Span horizon = {}, trajectory = {};
  std::vector<double> dts = {};  // the fixed steps, coarse first
};

// The stiffness experiment (experiments/stiffness_experiment.cpp): one parameter swept over
// decades and, at each value, every solver's cheapest run to `target_error` at `horizon`
// (experiments/metrics/cheapest.h), searched within a step budget.
struct StiffnessSweep {
  std::string parameter = {};  // the swept setting ("stiffness")
  std::vector<double> full = {}, quick = {};
  Span horizon = {};
  double target_error = 0;
  long max_steps_full = 0, max_steps_quick = 0;
};

// The round-off experiment (experiments/round_off_experiment.cpp): a fixed-step sweep carried
// on past the truncation error's fall, down to steps so small that each step's rounding adds
// up to more than the truncation error (the V of the total error against dt).
struct RoundOffStudy {
  std::vector<std::string> solvers = {};  // the full run's; quick: the first
  Span horizon = {};
  double dt_max = 0, dt_min = 0;
  double dt_min_quick = 0;  // quick: a shorter sweep (0: dt_min)
  int points_per_decade = 4;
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
  std::optional<AnimationUse> animation = {};
  std::optional<StartStudy> verlet_start = {};
  std::optional<IterationStudy> iterations = {};
  std::optional<PhaseErrorStudy> phase_error = {};
  std::optional<BounceStudy> bounces = {};
  std::optional<StiffnessSweep> stiffness = {};
  std::optional<RoundOffStudy> round_off = {};
};

// What a class requires a scene to declare; empty when it has all of it, else what is missing.
std::vector<std::string> missing_declarations(const SuiteUse& use);

}  // namespace solverlab
