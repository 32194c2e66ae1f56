// work-precision — error at the horizon T against cost, per scene, for every solver on one
// pair of axes: the fixed-step solvers (hand-written and library) over a dt sweep, the
// adaptive references (odeint dopri5, rkf78, bulirsch-stoer, rosenbrock4; GSL rkf45,
// rk8pd, msadams, msbdf, bsimp) over a tolerance sweep rtol = atol = 1e-3 .. 1e-12.
// Cost: f-evaluations counted by the harness (Jacobian evaluations are listed, not added),
// and wall time, the minimum of up to 3 timed runs, which stop once they total 0.1 s (Google
// Benchmark's min_time rule: a longer run is timed once, with no warm-up, its cold start a
// negligible part of it; a short one 3 times; experiments/metrics/score.h). The run that
// measures the error is the first timed run (no energy trace: this experiment uses none). Error: |s(T) - truth|_inf (experiments/metrics/truth.h);
// errors below 100 x the reference truth's error bar are flagged below_truth_floor.
// A failed or blown-up run is a row with error NA and its failure text.
// Scenes, horizons and step ranges: every scene that declares a work-precision sweep
// (experiments/suite_use.h, in the scene's own file).
// dts: 8 log-spaced from dt_max down to dt_min^(min(1, order_scale/p)) relative to dt_max for
// a solver of order p (order_scale 3 unless the scene says otherwise): higher orders reach
// round-off at larger steps, and the smallest steps of the order-2 range would only cost
// time at round-off. --quick keeps the 4 largest dts
// and the tolerances 1e-3, 1e-5, 1e-7, 1e-9 (the CI size: it does not reach 1e-8 for most).
// The wall-clock table is separate (work-precision-time-<problem>, a timing table): the
// error/f-evaluation table is identical across runs and --jobs.
// Report: per scene and target error (1e-2 .. 1e-8), the solver with the fewest f-evaluations
// (experiments/metrics/work_precision.h: log-log interpolation between sweep points, no extrapolation).
#include <algorithm>
#include <cmath>
#include <future>
#include <map>
#include <mutex>

#include "experiments/axis_range.h"
#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "support/names.h"
#include "experiments/metrics/score.h"
#include "experiments/metrics/truth.h"
#include "experiments/metrics/work_precision.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

using WorkScene = Declared<StepSweep>;

std::vector<WorkScene> scenes() { return declared_scenes(&SuiteUse::work_precision); }

constexpr int timing_repeats = 3;
constexpr double timing_min_time = 0.1;  // seconds
// The timing rule in words, for the axis, the captions and the summary.
const std::string timing_rule = "minimum of up to " + std::to_string(timing_repeats) + " timed runs, stopping at " +
                                format_number(timing_min_time) + " s of them";
const std::vector<double> targets = {1e-2, 1e-4, 1e-6, 1e-8};

const CsvRow header = {"scene", "solver", "family", "kind", "dt", "tol", "error", "f_evals",
                       "jac_evals", "steps", "stable", "failure", "truth", "reference_error_bar",
                       "below_truth_floor"};
const CsvRow time_header = {"scene", "solver", "family", "kind", "dt", "tol", "error", "f_evals",
                            "wall_seconds_min", "wall_seconds_median", "repeats", "stable"};

// Accepted-step budget of an adaptive run: far above what any reference needs here
// (rosenbrock4 at 1e-12 on rope-chain: ~4e4 steps) so that only a stalled run hits it.
// Extrapolation methods take ~100 f-evaluations per step and fewer than 300 steps here;
// gsl-bsimp stalls on rope-chain (steps of ~1e-9 from t = 0), so their budget is smaller
// to keep such a failure cheap. Exhausting it is a recorded failure.
long step_budget(const std::string& solver) {
  return make_solver(solver)->properties().extrapolation ? 500 : 100000;
}

// "1e-03..1e-09": the loosest and tightest tolerance of the table's adaptive runs.
std::string tolerance_range(const CsvTable& table) {
  double loosest = 0, tightest = INFINITY;
  for (const auto& r : table.records())
    if (r.text("tol") != missing_value) loosest = std::max(loosest, r.number("tol")), tightest = std::min(tightest, r.number("tol"));
  return std::isfinite(tightest) ? format_number(loosest) + ".." + format_number(tightest) : "none";
}

// One solver's sweep, cheapest first: dts (whole numbers of steps of T) or tolerances.
std::vector<Score> run_sweep(const WorkScene& s, const std::string& solver, bool quick) {
  auto probe = make_solver(solver);
  std::vector<Score> scores;
  const StepSweep& w = s.use;
  const double t_end = w.horizon.in_time(*make_scene(s.scene));
  // Full: 10 tolerances 1e-3..1e-12, 8 dts; quick: every other tolerance down to 1e-9 and
  // the 4 largest dts of the full sweep (the same points, without the expensive end).
  const int n = probe->is_adaptive() ? (quick ? 4 : 10) : (quick ? 4 : 8);
  for (int i = 0; i < n; ++i) {
    ScoreRequest rq{s.scene.problem, s.scene.settings, solver, 0, std::nullopt, t_end, timing_repeats};
    rq.trace_invariants = false;
    rq.min_time = timing_min_time;
    if (probe->is_adaptive()) {
      rq.tol = std::pow(10.0, -3.0 - (quick ? 2 * i : i));
      rq.solver += ":max_steps=" + std::to_string(step_budget(solver));
    } else {
      const double exponent = std::min(1.0, w.order_scale / probe->order());
      double dt_min = w.dt_max * std::pow(w.dt_min / w.dt_max, exponent);
      if (probe->properties().iterates_to_convergence) dt_min = std::max(dt_min, w.newton_dt_min);
      const double dt = w.dt_max * std::pow(dt_min / w.dt_max, i / 7.0);
      rq.dt = t_end / std::max(1.0, std::round(t_end / dt));
    }
    scores.push_back(score(rq));
  }
  return scores;
}

// The error table and the timing table come from the same runs: the first case to ask
// runs the sweep, the other waits for it (or reruns it in another shard: same numbers).
const std::vector<Score>& sweep(const WorkScene& s, const std::string& solver, bool quick) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_future<std::vector<Score>>> memo;
  const std::string key = s.scene.id() + "|" + solver + (quick ? "|quick" : "|full");
  std::promise<std::vector<Score>> promise;
  std::shared_future<std::vector<Score>> result;
  bool mine = false;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = memo.find(key);
    if (it == memo.end()) {
      it = memo.emplace(key, promise.get_future().share()).first;
      mine = true;
    }
    result = it->second;
  }
  if (mine) {
    try {
      promise.set_value(run_sweep(s, solver, quick));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return result.get();
}

CsvRow common(const WorkScene& s, const Score& r, const std::string& solver) {
  return {s.scene.label(), solver, solver_family(solver), r.tol ? "adaptive" : "fixed",
          r.tol ? missing_value : csv_number(*r.dt), r.tol ? csv_number(*r.tol) : missing_value,
          r.final_error ? csv_number(*r.final_error) : missing_value, std::to_string(r.rhs_evals)};
}

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  for (const auto& s : scenes()) {
    auto problem = make_scene(s.scene);
    for (const auto& solver : solvers_for(*problem, SolverKind::any)) {
      Case c{"work-precision/" + s.scene.id() + "/" + solver, "work-precision-" + s.scene.table_name(), header, {}};
      c.run = [s, solver, quick = config.quick] {
        std::vector<CsvRow> rows;
        for (const Score& r : sweep(s, solver, quick)) {
          CsvRow row = common(s, r, solver);
          const bool below = r.final_error && r.truth == "reference" &&
                             *r.final_error < 100 * r.reference_error_bar;
          row.insert(row.end(), {std::to_string(r.jac_evals), std::to_string(r.steps),
                                 r.stable ? "1" : "0", r.failure.value_or(""), r.truth,
                                 csv_number(r.reference_error_bar), below ? "1" : "0"});
          rows.push_back(std::move(row));
        }
        return rows;
      };
      all.push_back(c);
      c.id = "work-precision-time/" + s.scene.id() + "/" + solver;
      c.table = "work-precision-time-" + s.scene.table_name();
      c.header = time_header;
      c.run = [s, solver, quick = config.quick] {
        std::vector<CsvRow> rows;
        for (const Score& r : sweep(s, solver, quick)) {
          CsvRow row = common(s, r, solver);
          row.insert(row.end(), {csv_number(r.wall_seconds_min), csv_number(r.wall_seconds_median),
                                 std::to_string(r.timed_runs), r.stable ? "1" : "0"});
          rows.push_back(std::move(row));
        }
        return rows;
      };
      all.push_back(std::move(c));
    }
  }
  return all;
}

bool is_adaptive(const std::string& solver) { return make_solver(solver)->is_adaptive(); }

// Solvers of `candidates` ranked by the cost to reach 1e-6, then (not reaching it) by the
// smallest error they reached; the first `keep`.
std::vector<std::string> best(const std::vector<WorkPoint>& points,
                              const std::vector<std::string>& candidates, size_t keep) {
  std::vector<std::pair<std::pair<double, double>, std::string>> ranked;
  for (const auto& solver : candidates) {
    std::vector<WorkPoint> mine;
    double smallest = INFINITY;
    for (const auto& p : points)
      if (p.solver == solver) mine.push_back(p), smallest = std::min(smallest, p.error.value_or(INFINITY));
    const auto c = cost_to_reach(mine, 1e-6);
    ranked.push_back({{c ? c->cost : INFINITY, smallest}, solver});
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> kept;
  for (size_t i = 0; i < ranked.size() && i < keep; ++i) kept.push_back(ranked[i].second);
  return kept;
}

// A panel of the figure: its title and its solvers, in legend order.
struct Group {
  std::string title;
  std::vector<std::string> solvers;
};

// One panel per group, on the same axes. A solver none of whose runs has an error has no line:
// it is drawn by its failed runs alone, as points on the top edge.
Figure figure(const CsvTable& table, const std::vector<Group>& groups, const std::string& name,
              const std::string& title, const std::string& caption, const std::string& cost_column) {
  std::vector<std::string> solvers;
  for (const auto& g : groups) solvers.insert(solvers.end(), g.solvers.begin(), g.solvers.end());
  CsvTable part = table;
  std::erase_if(part.rows, [&](const CsvRow& r) {
    return std::find(solvers.begin(), solvers.end(), part.record(r).text("solver")) == solvers.end();
  });
  std::vector<std::string> failing, all_failed;
  std::vector<double> costs, errors;
  for (const auto& solver : solvers) {
    long runs = 0, failed = 0;
    for (const auto& r : part.records()) {
      if (r.text("solver") != solver) continue;
      ++runs, failed += r.text("error") == missing_value;
      costs.push_back(r.number(cost_column));
      if (r.text("error") != missing_value) errors.push_back(r.number("error"));
    }
    if (failed > 0) failing.push_back(solver);
    if (runs > 0 && failed == runs) all_failed.push_back(solver);
  }
  const auto x_range = decades_around(costs);
  auto y_range = decades_around(errors);
  // Failed runs (error NA) are drawn a decade above the largest error, on the top edge.
  if (y_range && !failing.empty()) (*y_range)[1] *= 10;
  const bool time = cost_column != "f_evals";
  const bool any_below = table.column("below_truth_floor") >= 0 &&  // the time tables have none
                         std::any_of(part.rows.begin(), part.rows.end(), [&](const CsvRow& r) {
                           return part.record(r).text("below_truth_floor") == "1";
                         });
  Figure f{name, title, caption, table.name};
  for (const auto& g : groups) {
    Panel p;
    p.title = g.title;
    p.x = {.label = time ? "wall time (s), the fastest timed run" : "f-evaluations (counted by the harness)",
           .scale = Scale::log};
    p.y = {.label = "error at T, max norm", .scale = Scale::log};
    if (x_range) p.x.min = (*x_range)[0], p.x.max = (*x_range)[1];
    if (y_range) p.y.min = (*y_range)[0], p.y.max = (*y_range)[1];
    for (const auto& solver : g.solvers) {
      const bool none = std::find(all_failed.begin(), all_failed.end(), solver) != all_failed.end();
      if (!none)
        p.series.push_back({.title = solver + (is_adaptive(solver) ? " (tol sweep)" : ""), .mark = Mark::line_and_points,
                            .look = solver_look(solver), .where = {{"solver", solver}}, .x = cost_column, .y = "error"});
      std::vector<std::array<double, 2>> failed_points;
      for (const auto& r : part.records())
        if (r.text("solver") == solver && r.text("error") == missing_value && y_range)
          failed_points.push_back({r.number(cost_column), (*y_range)[1]});
      if (!failed_points.empty())
      {
        Look cross = solver_look(solver);
        cross.point = failure_point, cross.point_size = 1.5;
        p.series.push_back({.title = none ? solver + ": every run failed" : "", .mark = Mark::points,
                            .look = cross, .points = failed_points});
      }
    }
    if (any_below)
      for (const auto& solver : g.solvers)
        p.series.push_back({.title = "below 100x truth error bar", .mark = Mark::points, .look = highlight_look(),
                            .where = {{"solver", solver}, {"below_truth_floor", "1"}}, .x = cost_column, .y = "error"});
    f.panels.push_back(std::move(p));
  }
  f.columns = int(std::min<size_t>(groups.size(), 3));
  f.width = groups.size() > 1 ? 1500 : 1100;
  f.height = groups.size() > 3 ? 1200 : 760;
  for (auto& p : f.panels) p.key = groups.size() > 1 ? KeyPlace::below : KeyPlace::right;
  if (!failing.empty())
    f.caption += " Points on the top edge, in their solver's colour and marker, are failed or blown-up runs "
                 "(error NA; the failure is in the CSV), of " + join_words(failing) + ".";
  f.caption += coincidence_sentence(curves_of(part, "solver", cost_column, "error"));
  return f;
}

// `solvers` in panels of at most `most` (so that each, with `extra` curves added to every
// panel, stays readable), split by `property` (titles for true and false), the larger parts
// in equal halves.
template <class Property>
std::vector<Group> grouped(const std::vector<std::string>& solvers, Property property, const std::string& yes,
                           const std::string& no, size_t most, const std::vector<std::string>& extra = {}) {
  std::vector<Group> groups;
  for (const bool value : {false, true}) {
    std::vector<std::string> members;
    for (const auto& s : solvers)
      if (property(*make_solver(s)) == value) members.push_back(s);
    if (members.empty()) continue;
    const size_t parts = (members.size() + most - 1) / most;
    for (size_t k = 0; k < parts; ++k) {
      Group g{value ? yes : no, {}};
      if (parts > 1) g.title += " (" + std::to_string(k + 1) + " of " + std::to_string(parts) + ")";
      for (size_t i = k * members.size() / parts; i < (k + 1) * members.size() / parts; ++i) g.solvers.push_back(members[i]);
      g.solvers.insert(g.solvers.end(), extra.begin(), extra.end());
      groups.push_back(std::move(g));
    }
  }
  if (groups.size() == 1) groups[0].title = "";
  return groups;
}

// What the step-doubling steppers among `solvers` cost (SolverProperties::step_doubling).
std::string doubling_sentence(const std::vector<std::string>& solvers) {
  std::string text;
  for (const auto& s : solvers) {
    const auto solver = make_solver(s);
    const auto f_evals = solver->f_evals_per_step();
    if (!solver->properties().step_doubling || !f_evals) continue;
    text += (text.empty() ? " " : "; ") + s + " costs " + std::to_string(*f_evals) +
            " f per step (step doubling)";
  }
  return text.empty() ? text : text + ".";
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& [name, table] : tables) {
    if (table.rows.empty()) continue;
    const bool time = name.rfind("work-precision-time-", 0) == 0;
    const std::string scene = table.row(0).text("scene");
    const auto points = work_points(table, time ? "wall_seconds_min" : "f_evals");
    std::vector<std::string> hand, library, adaptive;
    for (const auto& s : distinct(table, "solver"))
      (is_adaptive(s) ? adaptive : solver_family(s) == "hand-written" ? hand : library).push_back(s);
    if (time) {
      std::vector<Group> shown;
      for (const std::string family : {"hand-written", "odeint", "gsl"}) {
        std::vector<std::string> members;
        for (const auto& s : distinct(table, "solver"))
          if (solver_family(s) == family) members.push_back(s);
        if (!members.empty()) shown.push_back({family == "hand-written" ? "hand-written" : family == "odeint" ? "Boost.Odeint" : "GSL",
                                                  best(points, members, 3)});
      }
      all.push_back(figure(table, shown, name, "Work-precision (wall time) on " + scene,
                           "Error at T against wall-clock time (" + timing_rule + "), for the 3 fastest solvers to 1e-6 of each family, "
                           "one panel per family on the same axes. Times depend on "
                           "the machine and its load; the f-evaluation figures are the reproducible "
                           "measure, this one shows what the bookkeeping of each library costs on top.",
                           "wall_seconds_min"));
      continue;
    }
    const bool exact = table.row(0).text("truth") != "reference";  // exact or published: no error bar
    const std::string floor_note =
        exact ? " Errors are against " + truth_words(table.row(0).text("truth")) + "."
              : " Errors are against the " + truth_label() + " truth; black rings mark errors below "
                "100x its error bar (" + table.row(0).text("reference_error_bar") + "), which only bound the error.";
    const auto landmarks = best(points, adaptive, 2);
    const auto symplectic = [](const Solver& s) { return s.properties().symplectic; };
    const auto implicit = [](const Solver& s) { return s.properties().implicit; };
    all.push_back(figure(table, grouped(hand, symplectic, "symplectic", "not symplectic", 6, landmarks), name + "-hand-written",
                         "Work-precision on " + scene + ": the course's hand-written solvers",
                         "Error at T against f-evaluations over a dt sweep, with the two cheapest "
                         "adaptive references to 1e-6 (dashed) for scale. Down and left is better: "
                         "a line's slope is -p for a solver of order p, and the gap to the "
                         "references is the price of a fixed step." + floor_note, "f_evals"));
    all.push_back(figure(table, grouped(library, symplectic, "symplectic", "not symplectic", 6, landmarks), name + "-library-fixed",
                         "Work-precision on " + scene + ": Boost.Odeint and GSL fixed-step solvers",
                         "The library fixed-step peers of the course's solvers over the same dt sweep, "
                         "with the two cheapest adaptive references (tolerance sweep)." +
                             doubling_sentence(library) + " Implicit solvers' Newton iterations are "
                             "counted as f-evaluations." + floor_note, "f_evals"));
    all.push_back(figure(table, grouped(adaptive, implicit, "implicit (for stiff problems)", "explicit", 8), name + "-adaptive",
                         "Work-precision on " + scene + ": adaptive references, rtol = atol = " + tolerance_range(table),
                         "Each point is one tolerance. High-order explicit pairs (rkf78, rk8pd, "
                         "bulirsch-stoer) win at tight tolerances on smooth scenes; the stiff solvers "
                         "(rosenbrock4, msbdf, bsimp) pay for Jacobians (not counted on the x axis)." +
                             floor_note, "f_evals"));
  }
  return all;
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  std::vector<ReportTable> all;
  for (const auto& [name, table] : tables) {
    if (table.rows.empty() || name.rfind("work-precision-time-", 0) == 0) continue;
    const auto points = work_points(table);
    std::vector<WorkPoint> hand;
    for (const auto& p : points)
      if (solver_family(p.solver) == "hand-written") hand.push_back(p);
    const double floor = truth_floor(table);
    ReportTable t{"Fewest f-evaluations per target error: " + table.row(0).text("scene"),
                  "f-evaluations to reach each error at T, interpolated log-log between the two "
                  "sweep points around it (never extrapolated); '<=' marks the cost of the "
                  "cheapest sweep point when it already reached the target. A count of work, not of "
                  "time: which solver to use is the guide's (\"Which solver for which scene\"), by "
                  "measured wall time. " +
                      (floor > 0 ? "Errors below the truth's floor (100x its error bar, " +
                                       format_cost({"", floor, false}) + ") count as that floor."
                                 : "The truth is " + truth_words(table.row(0).text("truth")) + ", error bar 0."),
                  {"target error", "fewest f-evaluations", "f-evaluations", "fewest hand-written",
                   "f-evaluations"},
                  {}};
    for (double target : targets) {
      CsvRow row = {format_number(target)};
      for (const std::vector<WorkPoint>* set : {&points, static_cast<const std::vector<WorkPoint>*>(&hand)}) {
        const auto c = cheapest_for_target(*set, target);
        const CsvRow cells = target < floor ? CsvRow{"not measurable (truth floor)", ""}
                             : !c           ? CsvRow{"none reached", ""}
                                            : CsvRow{c->solver, format_cost(*c)};
        row.insert(row.end(), cells.begin(), cells.end());
      }
      t.rows.push_back(row);
    }
    all.push_back(t);
  }
  return all;
}

}  // namespace

Experiment work_precision_experiment() {
  std::vector<std::string> timing;
  for (const auto& s : scenes()) timing.push_back("work-precision-time-" + s.scene.table_name());
  return {"work-precision", "Work-precision: error against cost",
          "Error at T against f-evaluations (reproducible) and against wall time (" + timing_rule +
          "; machine-dependent, kept in separate tables) for every solver: "
          "fixed-step solvers over 8 dts, adaptive references over rtol = atol = 1e-3..1e-12 "
          "(with --quick: the 4 largest dts, and every other tolerance to 1e-9). "
          "Scenes: " + declared_text(scenes(), [](const auto& d) { return "T = " + d.use.horizon.text(*make_scene(d.scene)); }) +
              ". Failed runs are kept as rows with error NA.",
          cases, figures, timing, report_tables};
}

}  // namespace solverlab
