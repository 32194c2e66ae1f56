// verlet-start — how position Verlet's missing previous positions q0 are made decides its
// order (solvers/position_verlet.cpp): start=extrapolate (q0 = q1 - h v1 + (h^2/2) a1) keeps
// order 2; start=motionless (q0 = q1) gives the first step the velocity (q1 - q0)/h = 0 at
// t = -h/2 instead of v1 - (h/2) a1, an O(1) error when v1 != 0 and an O(h) one when the scene
// starts at rest, which the method then carries forever. For harmonic from rest the recursion
// q_{n+1} = 2 q_n - q_{n-1} - h^2 q_n with q_{-1} = q_0 = 1 is solved exactly by
// q_n = cos(n th) - tan(th/2) sin(n th), cos th = 1 - h^2/2: an amplitude error ~ h/2.
// Measured, against the exact solution, with velocity-verlet as the reference line:
//   error against time: max-norm state error and relative energy error |E - E0|/E_scale
//     (the problem's own energy()/energy_scale()), ~500 points a run through the observer;
//     harmonic dt = 0.02 over T = 50 (where the h/2 offset is 12x the O(T h^2/24) phase error
//     both starts share), kepler (e = 0.6) dt = 2 pi/400 over 10 orbits;
//   convergence: the final error against dt (converge(), experiments/metrics/convergence.h: order
//     fitted over errors in [100 x truth error bar, 1e-1]) on harmonic T = 10 and kepler one
//     orbit; 10 dts (quick: 5). Theory: extrapolate 2 everywhere; motionless 1 on harmonic
//     from rest, no convergence on harmonic v0 = 1 and on kepler (which starts at pericentre
//     with |v| = 2: from rest the moon falls straight into the centre).
#include "experiments/verlet_start_experiment.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "experiments/curve_facts.h"
#include "experiments/metrics/score.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

std::vector<StartScene> start_scenes() {
  std::vector<StartScene> all;
  for (const auto& d : declared_scenes(&SuiteUse::verlet_start)) {
    const StartStudy& u = d.use;
    auto variants = u.variants;
    if (variants.empty()) variants.push_back({"", {}});
    for (const auto& [suffix, settings] : variants) {
      Scene scene = d.scene;
      scene.settings.insert(scene.settings.end(), settings.begin(), settings.end());
      const auto p = make_scene(scene);
      all.push_back({scene, scene.table_name() + (suffix.empty() ? "" : "-" + suffix), u.dt.in_time(*p),
                     u.trace.in_time(*p), u.dt.text(*p), u.converge.in_time(*p), u.dt_min, u.dt_max,
                     u.converge.text(*p)});
    }
  }
  return all;
}

std::vector<std::string> start_solvers() {
  std::vector<std::string> specs;
  for (const auto& e : solver_registry()) {
    if (e.properties.one_step_twin.empty()) continue;
    const Parameters options = e.options();  // named: all() refers into it
    for (const auto& o : options.all()) {
      if (o.name != "start") continue;
      specs.push_back(e.properties.one_step_twin);
      for (const auto& c : o.choices) specs.push_back(e.name + ":start=" + c);
    }
  }
  return specs;
}

namespace {

// The reference lines: the one-step twins, among the multistep methods' starts.
bool is_reference(const std::string& spec) { return make_solver(spec)->is_one_step(); }

// The names of the studied methods, or of their references, for titles and captions.
std::string start_names(bool references) {
  std::vector<std::string> names;
  for (const auto& spec : start_solvers()) {
    const std::string name = spec.substr(0, spec.find(':'));
    if (is_reference(spec) == references && std::find(names.begin(), names.end(), name) == names.end())
      names.push_back(name);
  }
  return join_words(names);
}

}  // namespace

StartTrace trace_against_exact(const Problem& problem, const std::string& spec, double dt,
                               double t_end, long every) {
  auto solver = make_solver(spec);
  check_fits(*solver, problem);
  const RunOptions options = blow_up_checked_run(dt, t_end);
  const long n = step_count(options);
  const State s0 = problem.initial_state();
  const double e0 = problem.energy(s0), e_scale = problem.energy_scale(s0);
  const int nq = problem.position_count();
  StartTrace trace;
  State exact(s0.size());
  StartSample current;
  bool recorded = false;
  const Observer observe = [&](long step, double t, const State& s) {
    problem.exact(t, exact);
    current = {step, t, (s - exact).lpNorm<Eigen::Infinity>(),
               (s - exact).head(nq).lpNorm<Eigen::Infinity>(), (problem.energy(s) - e0) / e_scale};
    recorded = step % every == 0 || step == n;
    if (recorded) trace.samples.push_back(current);
  };
  trace.run = simulate(problem, *solver, options, observe);
  if (!recorded) trace.samples.push_back(current);  // the last finite step of a stopped run
  return trace;
}

Convergence start_convergence(const StartScene& s, const std::string& solver, int count) {
  std::vector<double> dts;
  for (int i = 0; i < count; ++i) dts.push_back(s.dt_min * std::pow(s.dt_max / s.dt_min, double(i) / (count - 1)));
  return converge({s.scene.problem, s.scene.settings, solver, dts, s.t_converge});
}

// No fitted order: the errors at the finest and the coarsest step that ran, each beside its
// own dt, and whether the error even falls as dt shrinks.
std::string order_text(const Convergence& c) {
  if (c.order) return format_order(*c.order);
  std::optional<size_t> coarsest, finest;  // dts decrease along the sweep
  int failed = 0;
  for (size_t i = 0; i < c.errors.size(); ++i) {
    if (!std::isfinite(c.errors[i])) {
      ++failed;
      continue;
    }
    if (!coarsest) coarsest = i;
    finest = i;
  }
  if (!coarsest) return "none (every run stopped: " + c.failures.front() + ")";
  auto at = [&](size_t i) {
    return format_significant(c.errors[i], 2) + " at dt " + format_significant(c.dts[i], 2);
  };
  const bool falls = c.errors[*finest] < c.errors[*coarsest];
  return "none (error " + at(*finest) + ", " + at(*coarsest) +
         (falls ? "" : ": it does not fall as dt shrinks") + (failed ? "; some runs stopped" : "") + ")";
}

namespace {

const CsvRow trace_header = {"scene", "solver", "dt", "step", "t", "error", "position_error",
                             "energy_error", "energy_error_size", "failure"};
const CsvRow convergence_header = {"scene", "solver", "dt", "error", "in_window", "fitted_order",
                                   "order_text", "failure"};

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  for (const StartScene& s : start_scenes()) {
    for (const auto& solver : start_solvers()) {
      Case trace{"verlet-start/trace/" + s.scene.id() + "/" + solver, "verlet-start-trace-" + s.key,
                 trace_header, [s, solver] {
                   auto problem = make_problem(s.scene.problem, s.scene.settings);
                   const long every = std::max(1L, std::lround(s.t_trace / s.dt) / 500);
                   const StartTrace tr = trace_against_exact(*problem, solver, s.dt, s.t_trace, every);
                   std::vector<CsvRow> rows;
                   for (const auto& p : tr.samples)
                     rows.push_back({s.scene.label(), solver, csv_number(s.dt), std::to_string(p.step),
                                     csv_number(p.t), csv_number(p.error), csv_number(p.position_error),
                                     csv_number(p.energy_error), csv_number(std::abs(p.energy_error)), &p == &tr.samples.back() ? tr.run.failure : ""});
                   return rows;
                 }};
      Case sweep{"verlet-start/convergence/" + s.scene.id() + "/" + solver,
                 "verlet-start-convergence-" + s.key, convergence_header, [s, solver, quick = config.quick] {
                   const Convergence c = start_convergence(s, solver, quick ? 5 : 10);
                   std::vector<CsvRow> rows;
                   for (size_t i = 0; i < c.dts.size(); ++i) {
                     const bool in = c.window_dt_max && c.dts[i] <= *c.window_dt_max && c.dts[i] >= *c.window_dt_min;
                     rows.push_back({s.scene.label(), solver, csv_number(c.dts[i]), csv_number(c.errors[i]),
                                     in ? "1" : "0", c.order ? csv_number(*c.order) : missing_value,
                                     order_text(c), c.failures[i]});
                   }
                   return rows;
                 }};
      all.push_back(std::move(trace));
      all.push_back(std::move(sweep));
    }
  }
  return all;
}

const StartScene& scene_of(const std::string& table) {
  static const auto all = start_scenes();
  for (const auto& s : all)
    if (table.ends_with("-" + s.key)) return s;
  return all.front();
}

// One series per solver of start_solvers(), from the figure's table: the one-step twin (the
// reference) in its own look, thick, under start=extrapolate, which coincides with it; the
// starts, all of one solver, take the palette in their option's order.
std::vector<Series> start_series(const std::string& x, const std::string& y, Mark mark,
                                 const std::vector<std::string>& titles) {
  std::vector<Series> all;
  const auto solvers = start_solvers();
  int slot = 0;
  for (size_t i = 0; i < solvers.size(); ++i) {
    Look look = is_reference(solvers[i]) ? solver_look(solvers[i]) : slot_look(slot++);
    if (is_reference(solvers[i])) look.width = 4;
    all.push_back({.title = i < titles.size() ? titles[i] : solvers[i], .mark = mark, .look = look,
                   .where = {{"solver", solvers[i]}}, .x = x, .y = y});
  }
  return all;
}

Figure trace_figure(const std::string& name, const CsvTable& table) {
  const StartScene& s = scene_of(name);
  const auto period = make_scene(s.scene)->period();
  Figure f;
  f.name = name;
  f.table = name;
  f.title = start_names(false) + "'s start on " + s.scene.label() + ", dt = " + s.dt_label +
            ": error and energy error against time";
  f.caption = "Top: max-norm error of the state against the exact solution; bottom: relative energy error "
              "|E - E0|/E_scale, both on a log axis; " + start_names(true) +
              " is the reference (thick). start=extrapolate takes the position before the first from a Taylor step, start=motionless "
              "takes the first position itself (velocity 0 before t = 0)." +
              range_sentence(curves_of(table, "solver", "t", "error"), true) +
              coincidence_sentence(curves_of(table, "solver", "t", "error"));
  Panel error, energy;
  error.y.label = "state error, max norm", error.y.scale = Scale::log;
  error.series = start_series("t", "error", Mark::line, {});
  energy.x.label = "t (time units" + (period ? "; period = " + period->formula + " = " +
                                                   format_significant(period->value, 4) : std::string()) + ")";
  error.x.label = energy.x.label;
  energy.y.label = "|E - E_0| / E_scale", energy.y.scale = Scale::log;
  energy.series = start_series("t", "energy_error_size", Mark::line, {});
  f.panels = {error, energy};
  f.shared_key = true;  // the same curves in both: one legend, and both panels as wide
  f.height = 900;
  return f;
}

// A slope guide through (dt, 3 error) over the sweep's dts, so as not to hide that point.
Series slope_guide(int slope, double dt, double error, double dt_min, double dt_max, Look look) {
  Series g{.title = "slope " + std::to_string(slope), .mark = Mark::line, .look = look};
  for (const double x : {dt_min, dt_max}) g.points.push_back({x, 3 * error * std::pow(x / dt, slope)});
  return g;
}

Figure convergence_figure(const std::string& name, const CsvTable& table) {
  std::vector<std::string> titles;
  for (const auto& solver : start_solvers()) {
    std::string order = "n/a";
    for (const auto& r : table.records())
      if (r.text("solver") == solver) order = r.text("order_text").substr(0, r.text("order_text").find(" ("));
    titles.push_back(solver + " (p = " + order + ")");
  }
  const StartScene& s = scene_of(name);
  Figure f;
  f.name = name;
  f.table = name;
  f.title = "Convergence of each start on " + s.scene.label() + ", final error at T = " +
            s.t_converge_text;
  f.caption = "Final error against the exact solution at the horizon, against dt, log-log; the legend gives "
              "the order fitted over errors below 1e-1 ('none' when no error is that small; points missing "
              "where a run blew up). Guides: slopes 1 and 2, through 3 times the reference's coarsest error." +
              coincidence_sentence(curves_of(table, "solver", "dt", "error"));
  Panel p;
  p.x.label = "step size dt (time units)", p.x.scale = Scale::log, p.x.min = s.dt_min, p.x.max = s.dt_max;
  p.y.label = "final error, max norm", p.y.scale = Scale::log;
  p.series = start_series("dt", "error", Mark::line_and_points, titles);
  // The guides through the reference's (the one-step twin's) coarsest point.
  for (const auto& r : table.records())
    if (is_reference(r.text("solver")) && r.text("error") != missing_value) {
      const double dt = r.number("dt"), error = r.number("error");
      p.series.push_back(slope_guide(2, dt, error, s.dt_min, s.dt_max, reference_look()));
      p.series.push_back(slope_guide(1, dt, error, s.dt_min, s.dt_max, highlight_look()));
      break;
    }
  f.panels = {p};
  return f;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& s : start_scenes()) {
    const std::string trace = "verlet-start-trace-" + s.key, sweep = "verlet-start-convergence-" + s.key;
    if (tables.count(trace)) all.push_back(trace_figure(trace, tables.at(trace)));
    if (tables.count(sweep)) all.push_back(convergence_figure(sweep, tables.at(sweep)));
  }
  return all;
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  ReportTable t;
  t.title = "Fitted order of each start";
  std::string declared;  // each spec's declared order (Solver::order())
  for (const auto& solver : start_solvers())
    declared += (declared.empty() ? "" : ", ") + solver + " " + std::to_string(make_solver(solver)->order());
  t.caption = "Order fitted by least squares over the asymptotic window (errors in [100 x truth error bar, "
              "1e-1]) of the final error against dt. Theory, the declared orders: " + declared +
              " (a start of order 1 is so only on a scene from rest: with a velocity it makes an O(1) "
              "error and converges to none).";
  t.header = {"solver"};
  std::vector<const CsvTable*> present;
  for (const auto& s : start_scenes()) {
    const auto c = tables.find("verlet-start-convergence-" + s.key);
    if (c == tables.end() || c->second.rows.empty()) continue;
    present.push_back(&c->second);
    t.header.push_back(c->second.row(0).text("scene"));
  }
  for (const auto& solver : start_solvers()) {
    CsvRow row = {solver};
    for (const CsvTable* c : present) {
      std::string text = missing_value;
      for (const auto& r : c->records())
        if (r.text("solver") == solver) text = r.text("order_text");
      row.push_back(text);
    }
    t.rows.push_back(row);
  }
  return {t};
}

}  // namespace

Experiment verlet_start_experiment() {
  std::vector<std::string> starts;
  for (const auto& spec : start_solvers())
    if (!is_reference(spec)) starts.push_back(spec);
  Experiment e{"verlet-start", start_names(false) + ": how the start sets the order",
               start_names(false) + " with each start (" + join_words(starts) + "), " +
                   start_names(true) + " as the reference: error and energy error against time against the exact solution (" +
                   [] {
                     std::vector<std::string> scenes;
                     for (const auto& s : start_scenes()) scenes.push_back(s.scene.label());
                     return join_words(scenes);
                   }() +
                   "), and the final error against dt with the fitted order.",
               cases, figures};
  e.report_tables = report_tables;
  return e;
}

}  // namespace solverlab
