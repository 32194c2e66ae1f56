// stiffness — what stiffness costs each solver. On every scene that declares
// a stiffness sweep (experiments/suite_use.h, StiffnessSweep; the undamped rope: K = 1e2 .. 1e6,
// 10 masses, T = 0.5 s), at each value of the swept parameter, each solver's cheapest run
// that meets the final error target (experiments/metrics/cheapest.h: the largest dt, a whole
// number of steps of T, or the loosest tolerance, checked against its neighbour), within the
// declared step budget. Drawn as cost against the parameter, log-log, two panels: f-evaluations
// (Jacobian evaluations not added) and wall time (median of 3 timed repeats of the answer).
// Theory: an explicit solver's stable step scales as 1/omega_max ~ K^(-1/2), so once stability
// and not accuracy sets its step its cost grows as sqrt(K); an A-stable implicit solver's step
// is set by accuracy alone. The crossover, where the cheapest implicit run becomes cheaper than
// the cheapest explicit one, is interpolated between the swept values (stiffness_experiment.h)
// and is in the summary. Solvers: every one that fits but the implicit extrapolation methods
// (solvers_of below); quick: the course's headline ones (showcase_solvers(1), experiments/case_helpers.h) and the
// implicit hand-written ones, three values of the parameter, a smaller step budget.
// And L-stability, on every stiff-class scene (the damped stiff rope): implicit Euler against
// implicit midpoint at a step far past the fast modes (ringing_rows below, stiffness_experiment.h).
#include "experiments/stiffness_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/case_helpers.h"
#include "experiments/metrics/cheapest.h"
#include "experiments/simulation.h"
#include "experiments/solver_groups.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

std::vector<SideCosts> side_costs(const CsvTable& table, const std::string& cost) {
  std::vector<SideCosts> out;
  for (const auto& r : table.records()) {
    if (r.text("met") != "1" || r.text(cost) == missing_value) continue;
    const double value = r.number("value"), c = r.number(cost);
    auto it = std::find_if(out.begin(), out.end(), [&](const SideCosts& s) { return s.value == value; });
    if (it == out.end()) it = out.insert(out.end(), SideCosts{value, {}, {}, "", ""});
    const bool implicit = r.text("implicit") == "1";
    auto& best = implicit ? it->implicit_cost : it->explicit_cost;
    if (!best || c < *best) {
      best = c;
      (implicit ? it->implicit_solver : it->explicit_solver) = r.text("solver");
    }
  }
  std::sort(out.begin(), out.end(), [](const SideCosts& a, const SideCosts& b) { return a.value < b.value; });
  return out;
}

namespace {

// implicit/explicit at a value; an unmet explicit side counts as infinitely expensive.
std::optional<double> ratio_of(const SideCosts& s) {
  if (!s.implicit_cost) return std::nullopt;
  if (!s.explicit_cost) return 0.0;
  return *s.implicit_cost / *s.explicit_cost;
}

}  // namespace

Crossover crossover(const std::vector<SideCosts>& sides) {
  // (value, ratio) where implicit cost more; nullopt after a value where no implicit run met
  // the target, which counts as implicit dearer by an unknown amount.
  std::optional<std::pair<double, double>> previous;
  bool first = true;
  for (const auto& s : sides) {
    const auto r = ratio_of(s);
    if (r && *r < 1) {
      if (first) return {std::nullopt, true};
      // Nothing to interpolate from (the implicit side missed the target just before) or the
      // explicit side stopped meeting it here: the crossing is placed at this value.
      if (!previous || *r == 0) return {s.value, false};
      const double x0 = std::log(previous->first), y0 = std::log(previous->second);
      const double x1 = std::log(s.value), y1 = std::log(*r);
      return {std::exp(x0 + (0 - y0) * (x1 - x0) / (y1 - y0)), false};
    }
    previous = r ? std::optional<std::pair<double, double>>{{s.value, *r}} : std::nullopt;
    first = false;
  }
  return {};
}

std::string crossover_text(const std::vector<SideCosts>& sides, const std::string& parameter) {
  const Crossover c = crossover(sides);
  if (sides.empty()) return "no run met the target";
  if (c.from_start) return "implicit cheaper from " + parameter + " = " + format_number(sides.front().value) + " on";
  if (!c.value) return "none up to " + parameter + " = " + format_number(sides.back().value);
  double below = sides.front().value, above = sides.back().value;
  for (const auto& s : sides) {
    if (s.value < *c.value) below = s.value;
    if (s.value >= *c.value) {
      above = s.value;
      break;
    }
  }
  return parameter + " = " + format_significant(*c.value, 2) + " (between " + format_number(below) + " and " +
         format_number(above) + ")";
}

namespace {

using StiffScene = Declared<StiffnessSweep>;
std::vector<StiffScene> scenes() { return declared_scenes(&SuiteUse::stiffness); }
std::string table_of(const StiffScene& s) { return "stiffness-" + s.scene.table_name(); }

const CsvRow header = {"scene", "value", "solver", "family", "implicit", "met", "dt", "tol", "steps",
                       "rhs_evals", "jac_evals", "wall_seconds_median", "error", "target", "minimal", "parameter"};

// Quick (the CI size): the course's headline solvers and the implicit hand-written ones (with
// every implicit library solver too the quick sweep took 72 s here, 2026-12-24: gsl-rk4imp 51 s
// and gsl-rk2imp 21 s at K = 1e6, cvode-bdf, rosenbrock4 and msbdf 3-5 s each). Full: every
// solver. Both sizes leave out the implicit extrapolation methods: one cheapest search of
// gsl-bsimp on the rope did not finish in 200 s here even with a 500-step budget (2026-12-17,
// K = 1e2 and 1e6; its steps stall near 1e-9), while every other library solver's took under
// 8 s at K = 1e6 with the full budget.
std::vector<std::string> solvers_of(const Problem& p, bool quick) {
  std::vector<std::string> out;
  const auto showcase = showcase_solvers(1);
  for (const auto& name : solvers_for(p, SolverKind::any)) {
    const SolverEntry& e = find_solver(name);
    const bool headline = std::find(showcase.begin(), showcase.end(), name) != showcase.end() ||
                          (e.properties.implicit && e.family == "hand-written");
    const bool stalls = e.properties.implicit && e.properties.extrapolation;
    if ((!quick || headline) && !stalls) out.push_back(name);
  }
  return out;
}

std::string optional_text(const std::optional<double>& v) { return v ? csv_number(*v) : missing_value; }

// The scene's settings without the swept one: "rope-chain masses=10".
Scene unswept(const StiffScene& s) {
  Scene scene{s.scene.problem, s.scene.settings};
  std::erase_if(scene.settings, [&](const std::string& kv) { return kv.rfind(s.use.parameter + "=", 0) == 0; });
  return scene;
}

std::vector<CsvRow> rows_of(const StiffScene& s, double value, const std::string& solver, bool quick) {
  std::vector<std::string> settings = unswept(s).settings;
  settings.push_back(s.use.parameter + "=" + format_number(value));
  const auto p = make_problem(s.scene.problem, settings);
  CheapestRequest rq{s.scene.problem, settings, solver, s.use.horizon.in_time(*p), s.use.target_error};
  rq.max_steps = quick ? s.use.max_steps_quick : s.use.max_steps_full;
  // Extrapolation methods take ~100 f-evaluations a step and gsl-bsimp stalls on the rope (steps
  // of ~1e-9 from t = 0): the same small budget as in work-precision keeps that failure cheap.
  if (find_solver(solver).properties.extrapolation) rq.max_steps = std::min(rq.max_steps, 500L);
  const Cheapest c = cheapest(rq);
  return {{Scene{s.scene.problem, settings}.label(), csv_number(value), solver, solver_family(solver),
           find_solver(solver).properties.implicit ? "1" : "0", c.met ? "1" : "0", optional_text(c.dt),
           optional_text(c.tol), std::to_string(c.steps), std::to_string(c.rhs_evals), std::to_string(c.jac_evals),
           csv_number(c.wall_seconds_median), optional_text(c.error), csv_number(c.target), c.minimal ? "1" : "0",
           s.use.parameter}};
}

// L-stability: the stiff scene started with its springs stretched 0.1 % (initial_stretch,
// problems/rope_chain.cpp), so every longitudinal mode rings from t = 0 (a compressed start
// would buckle: a physical instability, not a stiff decay), at dt = 2e-3 to T = 0.2 s (100
// steps): omega dt ~ 125 at the fastest mode, 9.5 at the slowest longitudinal one, where
// implicit midpoint's |R| = 1 - O(zeta/(omega dt)) ~ 0.97 a step and implicit Euler's
// 1/|1 - z| <= 1/9. The true fast modes die out in ~10 ms (damping). Larger stretches or steps
// make implicit midpoint's Newton fail on the ringing (1 % at dt = 5e-3: at t = 0.085 s,
// measured 2026-12-24); a failure is recorded in the table and named in the caption.
constexpr double ringing_dt = 2e-3, ringing_t_end = 0.2;
constexpr const char* ringing_start = "initial_stretch=1.001";
std::string ringing_table_of(const Scene& s) { return "l-stability-" + s.table_name(); }

// The stiff class's scenes (experiments/suite_use.h, SceneClass::stiff): where L-stability matters.
std::vector<Scene> stiff_scenes() {
  std::vector<Scene> out;
  for (const auto& entry : problem_registry())
    for (const auto& use : suite_uses(entry.name))
      if (use.scene_class == SceneClass::stiff) out.push_back({entry.name, use.settings, use.preset});
  return out;
}
const CsvRow ringing_header = {"solver", "t", "jump", "floor", "r_at_infinity", "failure"};

// The hand-written implicit solvers with a declared stability function (implicit Euler and
// implicit midpoint): the L-stable one beside the A-stable one.
std::vector<std::string> ringing_solvers() {
  std::vector<std::string> out;
  for (const auto& e : solver_registry())
    if (e.family == "hand-written" && e.properties.implicit && e.properties.stability_function) out.push_back(e.name);
  return out;
}

std::vector<CsvRow> ringing_rows(const Scene& s, const std::string& solver) {
  std::vector<std::string> settings = s.settings;
  settings.push_back(std::string(ringing_start));
  const auto p = make_problem(s.problem, settings);
  const Track tr = track(*p, solver, ringing_dt, ringing_t_end, 1);
  const SolverEntry& e = find_solver(solver);
  const double r = std::abs(e.properties.stability_function(e.options())(Complex(-1e12, 0)));
  std::vector<CsvRow> rows;
  const Eigen::Index q = p->position_count();  // positions only: metres
  const double floor = p->parameters().get("gravity") * ringing_dt * ringing_dt;
  for (size_t n = 1; n + 1 < tr.s.size(); ++n)
    rows.push_back({solver, csv_number(tr.t[n]),
                    csv_number((tr.s[n + 1] - 2 * tr.s[n] + tr.s[n - 1]).head(q).lpNorm<Eigen::Infinity>()), csv_number(floor), csv_number(r),
                    tr.run.failure});
  return rows;
}

Figure ringing_figure(const Scene& s, const CsvTable& t) {
  std::string verdicts;
  for (const auto& r : ringing_of(t))
    verdicts += (verdicts.empty() ? "" : "; ") + r.solver + " (|R(-inf)| = " + format_significant(r.r_at_infinity, 2) +
                ") " + ringing_verdict(r) + ": " + format_significant(r.first, 2) + " m at the first step, at most " +
                format_significant(r.late, 2) + " m over the second half (" + format_significant(r.late / r.floor, 2) +
                " x the floor)" +
                (r.failure.empty() ? "" : ", its run stopped: " + r.failure);
  Figure f;
  f.name = t.name;
  f.table = t.name;
  // The scene's settings are in the caption: the title fits the figure's width.
  f.title = "L-stability: fast modes at ω dt far above 1 (dt = " + format_number(ringing_dt) + ")";
  f.caption = "The stiff rope (" + s.label() + ") started with its springs stretched 0.1 % (" + std::string(ringing_start) + ", so every "
              "longitudinal mode starts ringing; damping kills them within ~10 ms in the true motion), at dt = " +
              format_number(ringing_dt) + " to T = " + format_number(ringing_t_end) + " s. Drawn: the second difference "
              "of the positions |q_(n+1) - 2 q_n + q_(n-1)|_inf, the fast modes' content (a mode rung at R = -1 adds 4 times its "
              "amplitude; the slow swing only ~ g dt^2 = " + format_significant(9.81 * ringing_dt * ringing_dt, 2) +
              " m, the floor). Verdict: over the run's second half the content stays within " + format_number(ringing_margin) +
              " x the floor: damps the fast modes; above it: keeps them ringing. " +
              verdicts + ". An L-stable method (R(z) -> 0 as z -> -inf) damps what it cannot resolve; an A-stable one "
              "with |R(-inf)| = 1 keeps it, undamped, at the wrong frequency.";
  Panel p;
  p.x.label = "time t (s)";
  p.y.label = "|q_(n+1) - 2 q_n + q_(n-1)|_∞ (m)", p.y.scale = Scale::log;
  for (const auto& solver : distinct(t, "solver"))
    p.series.push_back({.title = solver, .mark = Mark::line_and_points, .look = solver_look(solver),
                        .where = {{"solver", solver}}, .x = "t", .y = "jump"});
  if (!t.rows.empty()) {  // the floor and the verdict's margin over it
    const double floor = t.row(0).number("floor");
    p.lines.push_back({.at = floor, .title = "floor g dt² (the slow swing)"});
    p.lines.push_back({.at = ringing_margin * floor, .title = format_number(ringing_margin) + " × floor: damped below",
                       .look = highlight_look()});
  }
  f.panels = {p};
  return f;
}

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  for (const auto& s : scenes()) {
    const auto p = make_scene(s.scene);
    // Solver-major, so that each solver's rows are consecutive and its points join into a line.
    for (const auto& solver : solvers_of(*p, config.quick))
      for (double value : config.quick ? s.use.quick : s.use.full)
        all.push_back({"stiffness/" + s.scene.table_name() + "/" + format_number(value) + "/" + solver, table_of(s),
                       header, [s, value, solver, quick = config.quick] { return rows_of(s, value, solver, quick); }});
  }
  for (const auto& s : stiff_scenes())
    for (const auto& solver : ringing_solvers())
      all.push_back({"l-stability/" + s.table_name() + "/" + solver, ringing_table_of(s), ringing_header,
                     [s, solver] { return ringing_rows(s, solver); }});
  return all;
}

std::string cost_sentence(const CsvTable& t, const std::string& parameter) {
  std::string text;
  for (const auto& side : side_costs(t, "rhs_evals"))
    text += (text.empty() ? "" : "; ") + parameter + " = " + format_number(side.value) + ": explicit " +
            (side.explicit_cost ? side.explicit_solver + " " + format_significant(*side.explicit_cost, 3) : "none met it") +
            ", implicit " +
            (side.implicit_cost ? side.implicit_solver + " " + format_significant(*side.implicit_cost, 3) : "none met it");
  return text;
}

// [10^floor(log10 lo), 10^ceil(log10 hi)] of the values of `column` in the rows that met the
// target: every panel of a figure on the same range, so that panels compare at a glance.
std::pair<double, double> decades_of(const CsvTable& t, const std::string& column) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : t.records())
    if (r.text("met") == "1" && r.text(column) != missing_value && r.number(column) > 0)
      lo = std::min(lo, r.number(column)), hi = std::max(hi, r.number(column));
  if (!(lo <= hi)) return {1, 10};
  return {std::pow(10.0, std::floor(std::log10(lo))), std::pow(10.0, std::ceil(std::log10(hi)))};
}

// One figure of cost (`column`: f-evaluations or wall time) against the parameter, a panel per
// family group (experiments/solver_groups.h), each solver's met runs a curve in its own look, the crossover
// (when there is one by this cost) a vertical line in every panel.
Figure cost_figure(const StiffScene& s, const CsvTable& t, const std::string& column, const std::string& what) {
  const std::string& k = s.use.parameter;
  const auto [y_lo, y_hi] = decades_of(t, column);
  const auto sides = side_costs(t, column);
  const Crossover c = crossover(sides);
  Figure f;
  f.table = t.name;
  std::vector<std::string> drawn;  // a solver with no point is named in the caption, not drawn
  for (const auto& r : t.records())
    if (r.text("met") == "1" && std::find(drawn.begin(), drawn.end(), r.text("solver")) == drawn.end())
      drawn.push_back(r.text("solver"));
  // Room in each panel for the crossover's line: one solver fewer.
  for (const auto& g : family_groups(drawn, max_curves_per_panel - 1)) {
    Panel p;
    p.title = g.title;
    p.x.label = k, p.x.scale = Scale::log;
    if (!sides.empty()) p.x.min = sides.front().value, p.x.max = sides.back().value;
    p.y.label = what, p.y.scale = Scale::log, p.y.min = y_lo, p.y.max = y_hi;
    for (const auto& solver : g.solvers)
      p.series.push_back({.title = solver,
                          .mark = Mark::line_and_points,
                          .look = solver_look(solver),
                          .where = {{"solver", solver}, {"met", "1"}},
                          .x = "value",
                          .y = column});
    if (c.value)
      p.lines.push_back({.vertical = true, .at = *c.value, .title = "crossover, " + k + " = " + format_significant(*c.value, 2)});
    f.panels.push_back(std::move(p));
  }
  // One panel: its legend beside it; a grid: each panel's below it.
  for (auto& p : f.panels) p.key = f.panels.size() == 1 ? KeyPlace::right : KeyPlace::below;
  f.columns = std::min<int>(4, std::max<int>(1, int(f.panels.size())));
  const int rows = (int(f.panels.size()) + f.columns - 1) / f.columns;
  f.width = f.panels.size() == 1 ? 1000 : 100 + 420 * f.columns;
  f.height = f.panels.size() == 1 ? 620 : 140 + 520 * rows;
  return f;
}

Figure figure_of(const StiffScene& s, const CsvTable& t) {
  const std::string& k = s.use.parameter;
  std::vector<std::string> unmet;
  for (const auto& r : t.records())
    if (r.text("met") != "1") unmet.push_back(r.text("solver") + " at " + k + " = " + format_number(r.number("value")));
  Figure f = cost_figure(s, t, "rhs_evals", "f-evaluations");
  f.name = t.name;
  f.title = "f-evaluations of the cheapest run to error " + format_number(s.use.target_error) + " against " + k +
            ", " + unswept(s).label() + ", T = " + s.use.horizon.text(*make_scene(s.scene));
  f.caption = "Per solver, its cheapest run (largest dt or loosest tolerance, checked against its neighbour) whose "
              "final error is at most " + format_number(s.use.target_error) + ", against " + k + ", log-log, in "
              "f-evaluations (Jacobian evaluations not added; wall time in the next figure), one panel per family of "
              "solvers on the same axes. The cheapest explicit and implicit runs by f-evaluations: " +
              cost_sentence(t, k) + ". Crossover (implicit cheaper than explicit, the vertical line), by "
              "f-evaluations: " + crossover_text(side_costs(t, "rhs_evals"), k) + "." +
              (unmet.empty() ? std::string(" Every solver met the target.")
                             : " Missed the target within the step budget (no point there): " + join_words(unmet) + ".");
  return f;
}

Figure wall_figure_of(const StiffScene& s, const CsvTable& t) {
  const std::string& k = s.use.parameter;
  Figure f = cost_figure(s, t, "wall_seconds_median", "wall time (s)");
  f.name = t.name + "-wall";
  f.title = "Wall time of the cheapest run to error " + format_number(s.use.target_error) + " against " + k + ", " +
            unswept(s).label();
  f.caption = "The runs of the previous figure, in wall time: the median of 3 timed repeats of each cheapest run, "
              "log-log, one panel per family of solvers on the same axes. Crossover (implicit cheaper than explicit, "
              "the vertical line), by wall time: " + crossover_text(side_costs(t, "wall_seconds_median"), k) + ".";
  return f;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& s : scenes())
    if (auto it = tables.find(table_of(s)); it != tables.end()) {
      all.push_back(figure_of(s, it->second));
      all.push_back(wall_figure_of(s, it->second));
    }
  for (auto& f : figure_per_table(stiff_scenes(), tables, ringing_table_of, ringing_figure)) all.push_back(std::move(f));
  return all;
}

}  // namespace

std::vector<Ringing> ringing_of(const CsvTable& table) {
  std::vector<Ringing> out;
  for (const auto& solver : distinct(table, "solver")) {
    Ringing r{solver};
    std::vector<CsvRecord> rows;
    for (const auto& row : table.records())
      if (row.text("solver") == solver) rows.push_back(row);
    if (rows.empty()) continue;
    r.first = rows.front().number("jump");
    const double half = rows.back().number("t") / 2;
    for (const auto& row : rows) {
      if (row.number("t") >= half) r.late = std::max(r.late, row.number("jump"));
      r.floor = row.number("floor");
      r.r_at_infinity = row.number("r_at_infinity");
      r.failure = row.text("failure");
    }
    out.push_back(r);
  }
  return out;
}

std::string ringing_verdict(const Ringing& r) {
  return r.late <= ringing_margin * r.floor ? "damps the fast modes" : "keeps them ringing";
}

Experiment stiffness_experiment() {
  Experiment e{"stiffness", "Stiffness: what it costs each solver",
               "Each solver's cheapest run to a final error target as the stiffness grows, and where the cheapest "
               "implicit solver overtakes the cheapest explicit one: " +
                   declared_text(scenes(), [](const StiffScene& s) {
                     std::vector<std::string> values;
                     for (double v : s.use.full) values.push_back(format_number(v));
                     return s.use.parameter + " = " + join_words(values) + ", error " + format_number(s.use.target_error) +
                            " at T = " + s.use.horizon.text(*make_scene(s.scene));
                   }) +
                   " (quick: fewer values; the headline and the implicit hand-written solvers only). And, on each "
                   "stiff-class scene, L-stability: the hand-written implicit solvers with a declared R(z), each at a "
                   "step far past the fast modes, the fast modes' content against time.",
               cases, figures};
  for (const auto& s : scenes()) e.timing_tables.push_back(table_of(s));
  return e;
}

}  // namespace solverlab
