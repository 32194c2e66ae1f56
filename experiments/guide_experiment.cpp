// guide — the runs behind "Which solver for which scene" (reports/guide.h): for every scene
// that declares a work-precision sweep, every solver that fits it and every error target of
// its class (guide_targets), the `cheapest` search (experiments/metrics/cheapest.h: bisection
// of the step count or the tolerance to the target, shown minimal by its neighbour) over the
// work-precision horizon T; for every scene that declares a long run and every energy target
// of its class, the same search on max_rel_energy_error over the energy experiment's quick
// horizon, for the fixed-step solvers (the energy experiment classifies only them: a long-run
// row needs the class). Each answer is timed guide_repeats times in this process (median, min,
// max), and carries its f-evaluations, Jacobian evaluations, LU factorisations and linear
// solves (NA where a library does not report them).
// Pruning (the suite's cost): one run of the answer may take guide_run_seconds (1 ms in the
// quick suite). A probe run measures the solver's seconds per step on the scene (guide_probe_steps
// steps for a fixed-step solver, tol = the target for an adaptive one), which sets the search's
// step budget to what that time buys. A fixed-step solver whose order p predicts from the
// probe's error e a step count n0 (e/E)^(1/p) above its budget, or an adaptive one whose probe
// alone overran 4 x that time, is not searched (pruned, with the reason); every other search
// stops at its budget (met = 0 with its closest run). A time rule, like the work-precision
// timings: near the edge a rerun may prune a different solver.
#include "experiments/guide_experiment.h"

#include <algorithm>
#include <cmath>

#include "experiments/case_helpers.h"
#include "experiments/metrics/cheapest.h"
#include "experiments/metrics/score.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {

std::string GuideTarget::text() const {
  const std::string b = format_significant(bound, 2);
  switch (kind) {
    case TargetKind::error: return "error <= " + b + " at T";
    case TargetKind::energy: return "energy error <= " + b + " over the long run";
    case TargetKind::step: return "stable at omega_max dt >= " + b;
    case TargetKind::contact: return "every impact time of the exact law within " + b + " s";
  }
  return "";
}

std::vector<GuideTarget> guide_targets(SceneClass c) {
  using K = TargetKind;
  switch (c) {
    case SceneClass::smooth:
    case SceneClass::extreme: return {{K::error, 1e-3}, {K::error, 1e-6}};
    case SceneClass::conservative: return {{K::error, 1e-6}, {K::energy, 1e-2}, {K::energy, 1e-5}};
    // omega_max dt >= 4: past every explicit method's interval on the oscillatory axis (RK4's
    // imaginary extent is 2.83): a step only an implicit method takes, and inside the
    // stability search (up to omega_max dt = 8).
    case SceneClass::stiff: return {{K::error, 1e-2}, {K::error, 1e-4}, {K::energy, 1e-2}, {K::step, 4}};
    case SceneClass::contacts: return {{K::contact, 1e-2}, {K::contact, 1e-4}};
    case SceneClass::test_equation: return {};
  }
  return {};
}

std::string guide_pruning_rule() {
  return "each search's step budget is what one run can take in " + format_significant(guide_run_seconds * 1e3, 2) +
         " ms (" + format_significant(guide_run_seconds_quick * 1e3, 2) + " ms in the quick suite) at the seconds a step of a probe run took (" + std::to_string(guide_probe_steps) +
         " steps, or tol = the target); a fixed-step solver whose order p predicts from the probe's error e n0 (e/E)^(1/p) "
         "steps, more than that budget, or an adaptive one whose probe alone took 4 x that time, is "
         "pruned (its row says why)";
}

namespace {

const CsvRow header = {"scene", "solver", "family", "kind", "metric", "target", "t_end", "met", "minimal",
                       "dt", "tol", "error", "steps", "f_evals", "jac_evals", "factorisations", "linear_solves",
                       "wall_seconds_median", "wall_seconds_min", "wall_seconds_max", "repeats", "runs", "pruned"};

std::string count(std::optional<long> n) { return n ? std::to_string(*n) : missing_value; }

CsvRow row_of(const Scene& scene, const std::string& solver, const std::string& metric, const GuideTarget& target,
              double t_end, const Cheapest& c) {
  return {scene.label(), solver, solver_family(solver), c.adaptive ? "adaptive" : "fixed", metric,
          csv_number(target.bound), csv_number(t_end), c.met ? "1" : "0", c.minimal ? "1" : "0",
          c.dt ? csv_number(*c.dt) : missing_value, c.tol ? csv_number(*c.tol) : missing_value,
          c.error ? csv_number(*c.error) : missing_value, std::to_string(c.steps), std::to_string(c.rhs_evals),
          std::to_string(c.jac_evals), count(c.factorisations), count(c.linear_solves),
          csv_number(c.wall_seconds_median), csv_number(c.wall_seconds_min), csv_number(c.wall_seconds_max),
          std::to_string(guide_repeats), std::to_string(c.runs), ""};
}

CsvRow pruned_row(const Scene& scene, const std::string& solver, const std::string& metric,
                  const GuideTarget& target, double t_end, const std::string& why) {
  CsvRow r(header.size(), missing_value);
  r[0] = scene.label(), r[1] = solver, r[2] = solver_family(solver), r[3] = "fixed", r[4] = metric;
  r[5] = csv_number(target.bound), r[6] = csv_number(t_end), r[7] = "0", r[8] = "0";
  r.back() = why;
  return r;
}

struct Budget {
  long max_steps = 0;
  std::string pruned;  // why the search is not run; empty: run it
};

// The pruning probe: the search's step budget, or the reason to skip it.
Budget budget_of(const Scene& scene, const std::string& solver, CheapestMetric metric, double t_end, double target,
                 double run_seconds) {
  const auto s = make_solver(solver);
  ScoreRequest rq{scene.problem, scene.settings, solver, 0, std::nullopt, t_end};
  rq.trace_invariants = metric == CheapestMetric::energy;
  if (s->is_adaptive()) {
    rq.tol = target;
    rq.solver += ":max_steps=" + std::to_string(s->properties().extrapolation ? 500 : 100000);
  } else {
    rq.dt = t_end / double(guide_probe_steps);
  }
  const Score probe = score(rq);
  const double per_step = probe.wall_seconds_median / double(std::max(1L, probe.steps));
  Budget b;
  b.max_steps = std::max(guide_probe_steps, long(run_seconds / std::max(per_step, 1e-12)));
  if (s->properties().extrapolation) b.max_steps = std::min(b.max_steps, 500L);  // they stall on stiff chains
  if (s->is_adaptive()) {
    if (probe.wall_seconds_median > 4 * run_seconds)
      b.pruned = "its probe at tol = " + format_significant(target, 2) + " took " +
                 format_significant(probe.wall_seconds_median * 1e3, 2) + " ms, over 4 x the " +
                 format_significant(run_seconds * 1e3, 2) + " ms a run may take";
    return b;
  }
  const auto e = metric == CheapestMetric::energy ? probe.max_rel_energy_error : probe.final_error;
  if (!probe.stable || !e || !(*e > target)) return b;  // unstable: the search finds its step
  const double predicted = double(guide_probe_steps) * std::pow(*e / target, 1.0 / s->order());
  if (predicted > double(b.max_steps))
    b.pruned = "order " + std::to_string(s->order()) + ": error " + format_significant(*e, 2) + " at " +
               std::to_string(guide_probe_steps) + " steps predicts " + format_significant(predicted, 2) +
               " steps, above the " + std::to_string(b.max_steps) + " a run may take in " +
               format_significant(run_seconds * 1e3, 2) + " ms";
  return b;
}

std::vector<CsvRow> search(const Scene& scene, const std::string& solver, CheapestMetric metric, double t_end,
                           const std::vector<GuideTarget>& targets, double run_seconds) {
  std::vector<CsvRow> rows;
  const std::string metric_name = metric == CheapestMetric::energy ? "max_rel_energy_error" : "final_error";
  const auto s = make_solver(solver);
  for (const auto& target : targets) {
    const Budget b = budget_of(scene, solver, metric, t_end, target.bound, run_seconds);
    if (!b.pruned.empty()) {
      CsvRow row = pruned_row(scene, solver, metric_name, target, t_end, b.pruned);
      row[3] = s->is_adaptive() ? "adaptive" : "fixed";
      rows.push_back(row);
      continue;
    }
    CheapestRequest rq{scene.problem, scene.settings, solver, t_end, target.bound, metric};
    rq.max_steps = b.max_steps;
    rq.repeat = guide_repeats;
    if (s->is_adaptive()) rq.solver += ":max_steps=" + std::to_string(rq.max_steps);
    Cheapest c = cheapest(rq);
    c.solver = solver;
    rows.push_back(row_of(scene, solver, metric_name, target, t_end, c));
  }
  return rows;
}

std::vector<GuideTarget> of_kind(SceneClass c, TargetKind kind) {
  std::vector<GuideTarget> out;
  for (const auto& t : guide_targets(c))
    if (t.kind == kind) out.push_back(t);
  return out;
}

SceneClass class_of(const Scene& scene) {
  for (const auto& entry : problem_registry())
    if (entry.name == scene.problem)
      for (const auto& use : suite_uses(entry.name))
        if (use.settings == scene.settings && use.preset == scene.preset) return use.scene_class;
  return SceneClass::test_equation;
}

std::vector<Case> cases(const SuiteConfig& config) {
  const double run_seconds = config.quick ? guide_run_seconds_quick : guide_run_seconds;
  std::vector<Case> all;
  auto add = [&all](const Scene& scene, const std::string& solver, const char* what, auto run) {
    Case c;
    c.id = std::string("guide/") + what + "/" + scene.id() + "/" + solver;
    c.table = guide_table_prefix + scene.table_name();
    c.header = header;
    c.run = run;
    all.push_back(std::move(c));
  };
  for (const auto& d : declared_scenes(&SuiteUse::work_precision)) {
    const auto targets = of_kind(class_of(d.scene), TargetKind::error);
    if (targets.empty()) continue;
    const double t_end = d.use.horizon.in_time(*make_scene(d.scene));
    for (const auto& solver : solvers_for(*make_scene(d.scene), SolverKind::any))
      add(d.scene, solver, "error", [scene = d.scene, solver, t_end, targets, run_seconds] {
        return search(scene, solver, CheapestMetric::final_error, t_end, targets, run_seconds);
      });
  }
  for (const auto& d : declared_scenes(&SuiteUse::energy)) {
    const auto targets = of_kind(class_of(d.scene), TargetKind::energy);
    if (targets.empty()) continue;
    const double t_end = d.use.quick.in_time(*make_scene(d.scene));
    for (const auto& solver : solvers_for(*make_scene(d.scene), SolverKind::fixed_step))
      add(d.scene, solver, "energy", [scene = d.scene, solver, t_end, targets, run_seconds] {
        return search(scene, solver, CheapestMetric::energy, t_end, targets, run_seconds);
      });
  }
  return all;
}

}  // namespace

Experiment guide_experiment() {
  Experiment e;
  e.name = "guide";
  e.title = "The guide's searches: the cheapest run of each solver to each target";
  e.summary = "For each scene, solver and target of the guide, the cheapest search (bisection to the target, shown "
              "minimal by its neighbour) over the scene's horizon T, its answer timed " + std::to_string(guide_repeats) +
              " times in one process (median, min, max) with its f-evaluations, Jacobian evaluations, LU "
              "factorisations and linear solves. Pruning: " + guide_pruning_rule() + ".";
  e.cases = cases;
  e.figures = [](const Tables&) { return std::vector<Figure>{}; };
  for (const auto& entry : problem_registry())
    for (const auto& use : suite_uses(entry.name))
      if (use.work_precision || use.energy) {
        const std::string name = guide_table_prefix + Scene{entry.name, use.settings, use.preset}.table_name();
        if (std::find(e.timing_tables.begin(), e.timing_tables.end(), name) == e.timing_tables.end())
          e.timing_tables.push_back(name);
      }
  return e;
}

}  // namespace solverlab
