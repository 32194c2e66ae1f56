// The experiments of a plan (experiments/plan.h): each case of the file becomes one
// Experiment, whose suite cases run the figures it asks for, one solver (and step or
// tolerance) a case, through the metrics the built-in experiments use (trace_energy,
// track, converge, score, stability), and whose figures are drawn from the assembled
// tables alone. Captions describe what is plotted from the plan; every measured fact they
// or the legends state (drift classes, fitted orders, where a run stopped, stability
// limits) is read from the table.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "experiments/case_helpers.h"
#include "experiments/metrics/convergence.h"
#include "experiments/metrics/energy_trace.h"
#include "experiments/metrics/score.h"
#include "experiments/metrics/stability.h"
#include "experiments/metrics/truth.h"
#include "experiments/plan.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

constexpr int energy_samples = 300;
constexpr long adaptive_outputs = 1000;  // an adaptive run is sampled this many times over T
constexpr long max_trajectory_rows = 20000;  // at most, per run: smooth over many orbits

// One run of a case: a fixed-step solver at one dt, or an adaptive one at one tolerance.
struct Run {
  std::string solver, label;  // label: the solver, with its dt or tol when it has several
  std::optional<double> dt, tol;
  std::string spec() const { return tol ? spec_with_tolerance(solver, tol, 0) : solver; }
  std::string id() const { return solver + (dt ? "/dt=" + format_number(*dt) : "/tol=" + format_number(*tol)); }
};

bool adaptive(const std::string& solver) { return make_solver(solver)->is_adaptive(); }

std::vector<Run> runs_of(const PlanCase& pc) {
  std::vector<Run> runs;
  for (const auto& s : pc.solvers) {
    const bool a = adaptive(s);
    const auto& values = a ? pc.tols : pc.dts;
    for (size_t j = 0; j < values.size(); ++j) {
      Run r{s, s, std::nullopt, std::nullopt};
      (a ? r.tol : r.dt) = values[j];
      if (values.size() > 1) r.label += (a ? " tol=" : " dt=") + format_number(a ? values[j] : pc.given_dts[j]);
      runs.push_back(r);
    }
  }
  return runs;
}

// The sampling step of a run: its dt, or T / adaptive_outputs for an adaptive one.
double sample_step(const Run& r, const PlanCase& pc) {
  return r.dt ? *r.dt : pc.horizon.t_end / double(adaptive_outputs);
}

std::string optional_csv(const std::optional<double>& x) { return x ? csv_number(*x) : missing_value; }

// "kepler (eccentricity = 0.9)"
std::string scene_text(const PlanCase& pc) {
  std::string s;
  for (const auto& kv : pc.settings) {
    const auto eq = kv.find('=');
    s += (s.empty() ? "" : ", ") + kv.substr(0, eq) + " = " + kv.substr(eq + 1);
  }
  return pc.problem + (s.empty() ? "" : " (" + s + ")");
}

std::string horizon_text(const PlanCase& pc) {
  const std::string t = "T = " + format_significant(pc.horizon.t_end, 4);
  if (!pc.horizon.periods) return t;
  return format_number(*pc.horizon.periods) + (*pc.horizon.periods == 1 ? " period (" : " periods (") + t + ")";
}

// "dt = 0.001 (rounded to 0.000998 for a whole number of steps); tol = 1e-06 (rtol = atol)"
std::string steps_text(const PlanCase& pc) {
  std::vector<std::string> given, rounded;
  for (size_t j = 0; j < pc.given_dts.size(); ++j) {
    given.push_back(format_number(pc.given_dts[j]));
    if (pc.dts[j] != pc.given_dts[j]) rounded.push_back(format_significant(pc.dts[j], 6));
  }
  std::vector<std::string> tols;
  for (double t : pc.tols) tols.push_back(format_number(t));
  std::string s;
  if (!given.empty())
    s = "dt = " + join_words(given) +
        (rounded.empty() ? "" : " (rounded to " + join_words(rounded) + " for a whole number of steps of T)");
  if (!tols.empty()) s += (s.empty() ? "" : "; ") + std::string("tol = ") + join_words(tols) + " (rtol = atol)";
  return s;
}

// " Stopped early: euler at t = 3.1 (why)." from the last rows' failure columns, or "".
std::string stopped_sentence(const std::vector<CsvRecord>& last, const std::string& series) {
  std::string text;
  for (const auto& r : last)
    if (!r.text("failure").empty())
      text += (text.empty() ? "" : "; ") + r.text(series) +
              (r.text("failure_time") == missing_value ? "" : " at t = " + csv_significant(r.text("failure_time"), 3)) +
              " (" + r.text("failure") + ")";
  return text.empty() ? "" : " Stopped early: " + text + ".";
}

// The curves' column: the solver (palette colours) unless a solver has several runs.
std::string series_of(const CsvTable& t) {
  return distinct(t, "run").size() == distinct(t, "solver").size() ? "solver" : "run";
}

// One curve per value of `series` (in first-seen order), x and y read from the named columns,
// each in the next palette slot: a plan's few curves all in different colours.
std::vector<Series> curves_per_value(const CsvTable& t, const std::string& series, const std::string& x,
                                     const std::string& y, Mark mark, const std::vector<std::string>& titles = {}) {
  std::vector<Series> all;
  const auto values = distinct(t, series);
  for (size_t i = 0; i < values.size(); ++i)
    all.push_back({.title = i < titles.size() ? titles[i] : values[i], .mark = mark, .look = slot_look(int(i)),
                   .where = {{series, values[i]}}, .x = x, .y = y});
  return all;
}

// A one-panel figure, log-log, its legend beside it.
Panel log_log_panel(const std::string& x, const std::string& y, std::vector<Series> series) {
  Panel p;
  p.x.label = x, p.x.scale = Scale::log;
  p.y.label = y, p.y.scale = Scale::log;
  p.series = std::move(series);
  return p;
}

// ---- energy ----------------------------------------------------------------------------

const CsvRow energy_header = {"run", "solver", "dt", "tol", "t", "energy_error", "energy_envelope", "last",
                              "energy_class", "failure", "failure_time"};

std::vector<CsvRow> energy_rows(const PlanCase& pc, const Run& r) {
  const auto p = make_problem(pc.problem, pc.settings);
  const EnergyTrace tr = trace_energy(*p, r.spec(), sample_step(r, pc), pc.horizon.t_end, energy_samples);
  std::vector<CsvRow> rows;
  for (size_t i = 0; i < tr.samples.size(); ++i) {
    const EnergySample& s = tr.samples[i];
    const bool last = i + 1 == tr.samples.size();
    rows.push_back({r.label, r.solver, optional_csv(r.dt), optional_csv(r.tol), csv_number(s.t),
                    csv_number(s.energy_error), csv_number(s.energy_envelope), last ? "1" : "0",
                    last ? drift_name(classify_drift(tr.energy, tr.run.failed)) : "", last ? tr.run.failure : "",
                    last && tr.run.failed ? csv_number(tr.run.failure_time) : missing_value});
  }
  return rows;
}

Figure energy_figure(const PlanCase& pc, const CsvTable& t) {
  const std::string series = series_of(t);
  const auto last = last_row_per(t, series);
  std::vector<std::string> titles, names;
  for (const auto& r : last) titles.push_back(r.text(series) + ": " + r.text("energy_class")), names.push_back(r.text(series));
  Figure f;
  f.name = f.table = t.name;
  f.title = "Energy error on " + scene_text(pc) + ", " + horizon_text(pc);
  f.caption = "Relative energy error |E - E0|/E_scale against time, log-log, for " + join_words(names) + " on " +
              scene_text(pc) + ", " + steps_text(pc) + ", " + horizon_text(pc) +
              "; each point is the largest error since the previous one. The legend gives each run's class "
              "over the horizon: " + drift_rule() + "." + stopped_sentence(last, series);
  f.panels = {log_log_panel("t (" + make_problem(pc.problem, pc.settings)->time_unit() + ")", "|E - E_0| / E_scale",
                            curves_per_value(t, series, "t", "energy_envelope", Mark::line, titles))};
  return f;
}

// ---- trajectory ------------------------------------------------------------------------

CsvRow trajectory_header(const PlanCase& pc) {
  const auto names = make_problem(pc.problem, pc.settings)->component_names();
  return {"run", "solver", "t", names[0], names[1], "failure", "failure_time"};
}

const std::string exact_run = "exact";

std::vector<CsvRow> trajectory_rows(const PlanCase& pc, const std::optional<Run>& r) {
  const auto p = make_problem(pc.problem, pc.settings);
  const double step = r ? sample_step(*r, pc) : pc.horizon.t_end / double(max_trajectory_rows);
  const long steps = std::lround(pc.horizon.t_end / step);
  Track tr;
  if (r) {
    tr = track(*p, r->spec(), step, pc.horizon.t_end, std::max(1L, (steps + max_trajectory_rows - 1) / max_trajectory_rows));
  } else {  // the exact solution
    for (long k = 0; k <= steps; ++k) {
      tr.t.push_back(double(k) * step);
      tr.s.emplace_back();
      p->exact(tr.t.back(), tr.s.back());
    }
  }
  std::vector<CsvRow> rows;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const bool last = i + 1 == tr.t.size();
    rows.push_back({r ? r->label : exact_run, r ? r->solver : exact_run, csv_number(tr.t[i]), csv_number(tr.s[i][0]),
                    csv_number(tr.s[i][1]), last ? tr.run.failure : "",
                    last && tr.run.failed ? csv_number(tr.run.failure_time) : missing_value});
  }
  return rows;
}

// The window every panel shows: the exact solution's extent, else every run's that
// reached T (all runs when none did), padded (more above, where the legend is).
std::array<Axis, 2> panel_axes(const CsvTable& t) {
  const auto last = last_row_per(t, "run");
  const bool exact = std::any_of(last.begin(), last.end(), [](const CsvRecord& r) { return r.text("run") == exact_run; });
  const bool any_whole = std::any_of(last.begin(), last.end(), [](const CsvRecord& r) { return r.text("failure").empty(); });
  std::vector<std::string> shown;
  for (const auto& r : last)
    if (exact ? r.text("run") == exact_run : !any_whole || r.text("failure").empty()) shown.push_back(r.text("run"));
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const auto& r : t.records()) {
    if (std::find(shown.begin(), shown.end(), r.text("run")) == shown.end()) continue;
    for (int k = 0; k < 2; ++k) {
      const double v = r.number(t.header[3 + k]);
      if (std::isfinite(v)) lo[k] = std::min(lo[k], v), hi[k] = std::max(hi[k], v);
    }
  }
  std::array<Axis, 2> axes;
  for (int k = 0; k < 2; ++k) {
    axes[k].label = t.header[3 + k];
    if (!(lo[k] <= hi[k])) continue;
    const double pad = 0.1 * (hi[k] - lo[k]) + 1e-9;
    axes[k].min = lo[k] - pad, axes[k].max = hi[k] + pad;
  }
  return axes;
}

// The row a run stopped at, as a point: (a, b) of its last row, when it failed.
std::optional<std::array<double, 2>> stop_point(const CsvRecord& last, const std::string& a, const std::string& b) {
  if (last.text("failure").empty() || last.text(a) == missing_value || last.text(b) == missing_value) return std::nullopt;
  return std::array<double, 2>{last.number(a), last.number(b)};
}

Figure trajectory_figure(const PlanCase& pc, const CsvTable& t) {
  const std::string a = t.header[3], b = t.header[4];
  const auto last = last_row_per(t, "run");
  const bool exact = std::any_of(last.begin(), last.end(), [](const CsvRecord& r) { return r.text("run") == exact_run; });
  const auto [x_axis, y_axis] = panel_axes(t);
  Figure f;
  f.name = f.table = t.name;
  f.title = "(" + a + ", " + b + ") on " + scene_text(pc) + ", " + horizon_text(pc) + ": one panel per run";
  int slot = 0;
  for (const auto& r : last) {
    const std::string run = r.text("run");
    if (run == exact_run) continue;
    Panel p;
    p.title = run + (r.text("failure").empty() ? "" : " (stopped at t = " + csv_significant(r.text("failure_time"), 3) + ")");
    p.x = x_axis, p.y = y_axis;
    if (exact) {
      Look thick = reference_look();
      thick.width = 5, thick.dash = 1;  // solid: a dashed closed curve reads as a polygon
      p.series.push_back({.title = "exact", .look = thick, .where = {{"run", exact_run}}, .x = a, .y = b});
    }
    // Its own curve has no legend entry: the panel's title names it.
    p.series.push_back({.title = "", .look = slot_look(slot++), .where = {{"run", run}}, .x = a, .y = b});
    if (const auto stop = stop_point(r, a, b))
      p.series.push_back({.title = "stopped", .mark = Mark::points, .look = highlight_look(), .points = {*stop}});
    p.key = KeyPlace::below;
    f.panels.push_back(std::move(p));
  }
  f.columns = int(std::min<size_t>(3, std::max<size_t>(1, f.panels.size())));
  f.shared_key = true;  // "exact" and "stopped" mean the same in every panel
  f.height = 140 + 380 * int((f.panels.size() + size_t(f.columns) - 1) / size_t(f.columns));
  f.caption = "Each panel: one run's (" + a + ", " + b + "), the state's first two components, " +
              (exact ? "over the exact solution in thick grey, " : "") + "on the same axes in every panel; " +
              steps_text(pc) + (pc.tols.empty() ? "" : ", adaptive runs sampled " + std::to_string(adaptive_outputs) +
                                                       " times over T") + "." + stopped_sentence(last, "run");
  return f;
}

// ---- convergence -----------------------------------------------------------------------

const CsvRow convergence_header = {"solver", "dt", "tol", "error", "f_evals", "fitted_order", "truth", "failure"};

std::vector<CsvRow> convergence_rows(const PlanCase& pc, const std::string& solver) {
  ConvergenceRequest rq{pc.problem, pc.settings, solver, {}, pc.horizon.t_end};
  (adaptive(solver) ? rq.tols : rq.dts) = adaptive(solver) ? pc.tols : pc.dts;
  const Convergence c = converge(rq);
  std::vector<CsvRow> rows;
  for (size_t i = 0; i < c.dts.size(); ++i)
    rows.push_back({solver, csv_number(c.dts[i]), c.tols.empty() ? missing_value : csv_number(c.tols[i]),
                    std::isfinite(c.errors[i]) ? csv_number(c.errors[i]) : missing_value, std::to_string(c.f_evals[i]),
                    optional_csv(c.order), c.truth, c.failures[i]});
  return rows;
}

std::string against(const CsvTable& t) {
  return truth_words(t.rows.empty() ? "exact" : t.row(0).text("truth"));
}

Figure convergence_figure(const PlanCase& pc, const CsvTable& t) {
  std::vector<std::string> titles;
  for (const auto& r : last_row_per(t, "solver"))
    titles.push_back(r.text("solver") + " (p = " +
                     (r.text("fitted_order") == missing_value ? "n/a" : format_order(r.number("fitted_order"))) + ")");
  Figure f;
  f.name = f.table = t.name;
  f.title = "Convergence on " + scene_text(pc) + ", " + horizon_text(pc);
  f.caption = "Global error at T against the step size, log-log, " + steps_text(pc) +
              (pc.tols.empty() ? "" : "; an adaptive solver's step is its mean step T/steps at each tolerance") +
              "; errors against " + against(t) + ". The legend gives each solver's order fitted over its "
              "asymptotic window (errors below 1e-1, above the truth's or round-off's floor).";
  f.panels = {log_log_panel("step size dt (" + make_problem(pc.problem, pc.settings)->time_unit() + ")",
                            "global error at T, max norm",
                            curves_per_value(t, "solver", "dt", "error", Mark::line_and_points, titles))};
  return f;
}

// ---- work-precision --------------------------------------------------------------------

const CsvRow work_header = {"solver", "kind", "dt", "tol", "error", "f_evals", "truth", "failure"};

std::vector<CsvRow> work_rows(const PlanCase& pc, const std::string& solver) {
  std::vector<CsvRow> rows;
  for (const auto& r : runs_of(pc)) {
    if (r.solver != solver) continue;
    const Score s = score({pc.problem, pc.settings, solver, r.dt.value_or(0), r.tol, pc.horizon.t_end});
    rows.push_back({solver, r.tol ? "adaptive" : "fixed", optional_csv(r.dt), optional_csv(r.tol),
                    optional_csv(s.final_error), std::to_string(s.rhs_evals), s.truth, s.failure.value_or("")});
  }
  return rows;
}

Figure work_figure(const PlanCase& pc, const CsvTable& t) {
  std::vector<std::string> failed;
  for (const auto& r : t.records())
    if (r.text("error") == missing_value)
      failed.push_back(r.text("solver") + " at " + (r.text("dt") != missing_value ? "dt = " + r.text("dt") : "tol = " + r.text("tol")));
  Figure f;
  f.name = f.table = t.name;
  f.title = "Work-precision on " + scene_text(pc) + ", " + horizon_text(pc);
  f.caption = "Error at T against f-evaluations (counted by the harness), log-log, " + steps_text(pc) +
              "; errors against " + against(t) + "." +
              (failed.empty() ? "" : " Failed runs (error NA, no point; the failure is in the CSV): " + join_words(failed) + ".");
  f.panels = {log_log_panel("f-evaluations", "error at T, max norm",
                            curves_per_value(t, "solver", "f_evals", "error", Mark::line_and_points))};
  return f;
}

// ---- stability -------------------------------------------------------------------------

const CsvRow stability_header = {"solver", "max_stable_dt", "limit_above_search", "criterion", "verdict"};

std::vector<CsvRow> stability_rows(const PlanCase& pc, const std::string& solver) {
  const Stability s = stability({pc.problem, pc.settings, solver});
  return {{solver, optional_csv(s.max_stable_dt), s.limit_above_search ? "1" : "0", s.criterion, s.verdict}};
}

Figure stability_figure(const PlanCase& pc, const CsvTable& t) {
  const double largest = *std::max_element(pc.dts.begin(), pc.dts.end());
  std::vector<std::string> stable, unstable;
  for (const auto& r : t.records())
    (r.text("max_stable_dt") != missing_value && r.number("max_stable_dt") >= largest ? stable : unstable)
        .push_back(r.text("solver"));
  Figure f;
  f.name = f.table = t.name;
  f.title = "Largest stable dt on " + scene_text(pc);
  f.caption = "Bars: the largest stable dt of each fixed-step solver, log scale, " +
              (t.rows.empty() ? std::string() : t.row(0).text("criterion")) + "; dashed lines: the plan's dt. " +
              "Stable at the largest plan dt (" + format_significant(largest, 4) + "): " +
              (stable.empty() ? "none" : join_words(stable)) + "; not: " + (unstable.empty() ? "none" : join_words(unstable)) + ".";
  // A bar per solver at x = 1, 2, ... named by its tic; the plan's dts as horizontal lines.
  Panel p;
  p.y.label = "largest stable dt", p.y.scale = Scale::log;
  p.x.min = 0.3, p.x.max = double(t.rows.size()) + 0.7;
  Series bars{.title = "largest stable dt", .mark = Mark::boxes, .look = slot_look(0)};
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const CsvRecord r = t.record(t.rows[i]);
    p.x.tics.push_back({double(i + 1), r.text("solver")});
    if (r.text("max_stable_dt") != missing_value) bars.points.push_back({double(i + 1), r.number("max_stable_dt")});
  }
  p.series = {bars};
  for (size_t i = 0; i < pc.dts.size(); ++i)
    p.lines.push_back({.at = pc.dts[i], .title = "plan dt = " + format_significant(pc.dts[i], 3), .look = slot_look(int(i) + 1)});
  f.panels = {p};
  return f;
}

// ---- the experiment --------------------------------------------------------------------

Experiment experiment_of(const Plan& plan, size_t k) {
  const PlanCase pc = plan.cases[k];
  Experiment e;
  e.name = "case" + std::to_string(k + 1);
  e.title = plan.title + (plan.cases.size() > 1 ? " (case " + std::to_string(k + 1) + ": " + pc.problem + ")" : "");
  e.summary = "From the plan: " + join_words(pc.solvers) + " on " + scene_text(pc) + ", " + horizon_text(pc) + ", " +
              steps_text(pc) + ". Figures: " + join_words(pc.figures) + ".";
  e.cases = [pc, name = e.name](const SuiteConfig&) {  // --quick does not change a plan
    std::vector<Case> all;
    auto add = [&](const std::string& kind, const std::string& id, CsvRow header, std::function<std::vector<CsvRow>()> run) {
      all.push_back({name + "/" + kind + "/" + id, name + "-" + kind, std::move(header), std::move(run)});
    };
    for (const auto& kind : pc.figures) {
      if (kind == "energy")
        for (const auto& r : runs_of(pc)) add(kind, r.id(), energy_header, [pc, r] { return energy_rows(pc, r); });
      if (kind == "trajectory") {
        if (make_problem(pc.problem, pc.settings)->has_exact())
          add(kind, exact_run, trajectory_header(pc), [pc] { return trajectory_rows(pc, std::nullopt); });
        for (const auto& r : runs_of(pc)) add(kind, r.id(), trajectory_header(pc), [pc, r] { return trajectory_rows(pc, r); });
      }
      for (const auto& s : pc.solvers) {
        if (kind == "convergence") add(kind, s, convergence_header, [pc, s] { return convergence_rows(pc, s); });
        if (kind == "work-precision") add(kind, s, work_header, [pc, s] { return work_rows(pc, s); });
        if (kind == "stability" && !adaptive(s)) add(kind, s, stability_header, [pc, s] { return stability_rows(pc, s); });
      }
    }
    return all;
  };
  e.figures = [pc, name = e.name](const Tables& tables) {
    std::vector<Figure> all;
    for (const auto& kind : pc.figures) {
      const auto it = tables.find(name + "-" + kind);
      if (it == tables.end() || it->second.rows.empty()) continue;
      const CsvTable& t = it->second;
      all.push_back(kind == "energy"           ? energy_figure(pc, t)
                    : kind == "trajectory"     ? trajectory_figure(pc, t)
                    : kind == "convergence"    ? convergence_figure(pc, t)
                    : kind == "work-precision" ? work_figure(pc, t)
                                               : stability_figure(pc, t));
    }
    return all;
  };
  return e;
}

}  // namespace

std::vector<Experiment> plan_experiments(const Plan& plan) {
  std::vector<Experiment> all;
  for (size_t k = 0; k < plan.cases.size(); ++k) all.push_back(experiment_of(plan, k));
  return all;
}

}  // namespace solverlab
