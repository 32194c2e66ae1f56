// round-off — the total error at T against dt, carried on past the truncation error's fall
// to steps so small that the rounding of each step adds up to more: the V (the
// extremes). Per solver the sweep runs from dt_max down to dt_min, `points_per_decade`
// log-spaced steps a decade, each a whole number of steps of T, on a scene with an exact
// solution (so that the truth adds no floor). The figure draws beside the errors the two
// lines whose sum makes the V (experiments/metrics/round_off.h): the truncation C dt^p, C
// fitted on the coarse arm, and the random walk of rounding eps |s| sqrt(T/dt); and the worst
// case, rounding added up linearly, eps |s| T/dt (experiments/metrics/order_window.h).
// Scenes: those that declare `round_off` (experiments/suite_use.h); quick: the first solver,
// down to dt_min_quick.
#include <algorithm>
#include <cmath>

#include "experiments/round_off_experiment.h"

#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/metrics/convergence.h"
#include "experiments/metrics/order_window.h"
#include "problems/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

using RoundOffScene = Declared<RoundOffStudy>;
std::vector<RoundOffScene> scenes() { return declared_scenes(&SuiteUse::round_off); }
std::string table_of(const RoundOffScene& s) { return "round-off-" + s.scene.table_name(); }

const CsvRow header = {"scene", "solver", "declared_order", "dt", "steps", "error", "f_evals",
                       "rounding_bound", "rounding_walk", "truncation_line", "least", "t_end", "state_scale"};

std::vector<double> steps_of(const RoundOffStudy& use, bool quick) {
  const double dt_min = quick && use.dt_min_quick > 0 ? use.dt_min_quick : use.dt_min;
  const int n = int(std::round(std::log10(use.dt_max / dt_min) * use.points_per_decade)) + 1;
  std::vector<double> dts;
  for (int i = 0; i < n; ++i) dts.push_back(use.dt_max * std::pow(dt_min / use.dt_max, double(i) / (n - 1)));
  return dts;
}

std::vector<CsvRow> rows_of(const RoundOffScene& s, const std::string& solver, bool quick) {
  const double t_end = s.use.horizon.in_time(*make_scene(s.scene));
  const Convergence c = converge({s.scene.problem, s.scene.settings, solver, steps_of(s.use, quick), t_end});
  const VShape v = v_shape(c.dts, c.errors, c.declared_order);
  std::vector<CsvRow> rows;
  for (size_t i = 0; i < c.dts.size(); ++i) {
    const double truncation =
        v.truncation_constant ? *v.truncation_constant * std::pow(c.dts[i], c.declared_order) : NAN;
    rows.push_back({s.scene.label(), solver, std::to_string(c.declared_order), csv_number(c.dts[i]),
                    std::to_string(c.steps[i]), csv_number(c.errors[i]), std::to_string(c.f_evals[i]),
                    csv_number(roundoff_floor_estimate(c.dts[i], t_end, c.state_scale)),
                    csv_number(rounding_walk(c.dts[i], t_end, c.state_scale)), csv_number(truncation),
                    v.least == i ? "1" : "0", csv_number(t_end), csv_number(c.state_scale)});
  }
  return rows;
}

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  for (const auto& s : scenes())
    for (size_t k = 0; k < (config.quick ? 1 : s.use.solvers.size()); ++k) {
      const std::string solver = s.use.solvers[k];
      all.push_back({"round-off/" + s.scene.id() + "/" + solver, table_of(s), header,
                     [s, solver, quick = config.quick] { return rows_of(s, solver, quick); }});
    }
  return all;
}

std::string signed_slope(const std::optional<double>& slope) {
  return slope ? format_significant(*slope, 2) : std::string("n/a");
}

}  // namespace

std::vector<SolverV> solver_vs(const CsvTable& t) {
  std::vector<SolverV> out;
  for (const auto& solver : distinct(t, "solver")) {
    SolverV s{.solver = solver};
    for (const auto& r : t.records()) {
      if (r.text("solver") != solver) continue;
      s.dts.push_back(r.number("dt"));
      s.errors.push_back(r.text("error") == missing_value ? NAN : r.number("error"));
      s.order = int(r.number("declared_order"));
      s.t_end = r.number("t_end");
      s.state_scale = r.number("state_scale");
    }
    s.v = v_shape(s.dts, s.errors, s.order);
    if (s.v.truncation_constant) s.predicted_dt = predicted_least_dt(*s.v.truncation_constant, s.order, s.t_end, s.state_scale);
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

// Per solver, from the table's own numbers: where the error is least, the slopes of both arms
// and the least dt the two lines predict.
std::string v_sentence(const CsvTable& t) {
  std::string text;
  for (const auto& s : solver_vs(t)) {
    const VShape& v = s.v;
    text += (text.empty() ? "" : "; ") + s.solver + ": ";
    if (!v.least) {
      text += "no run finished";
      continue;
    }
    text += "least error " + format_significant(v.least_error, 2) + " at dt = " + format_significant(v.least_dt, 2);
    if (s.predicted_dt) text += " (predicted " + format_significant(*s.predicted_dt, 2) + ")";
    text += ", slope " + signed_slope(v.truncation_slope) + " above it";
    text += v.is_v ? " and " + signed_slope(v.rounding_slope) + " below it, where the error has risen " +
                         std::to_string(std::lround(s.errors.back() / v.least_error)) + "x by dt = " +
                         format_significant(s.dts.back(), 2)
                   : ", no rise of a decade below it down to dt = " + format_significant(s.dts.back(), 2);
  }
  return text;
}

Figure figure_of(const RoundOffScene& s, const CsvTable& t) {
  const auto solvers = distinct(t, "solver");
  // The y range of the errors: the truncation lines run on far below the bottom of the V.
  double lowest = INFINITY, highest = 0;
  for (const auto& r : t.records())
    if (r.text("error") != missing_value && r.number("error") > 0)
      lowest = std::min(lowest, r.number("error")), highest = std::max(highest, r.number("error"));
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = "Round-off: total error against dt on " + s.scene.label() + ", T = " +
            s.use.horizon.text(*make_scene(s.scene));
  f.caption = "Error at T against the exact solution, log-log, as the step shrinks (" +
              std::to_string(s.use.points_per_decade) + " steps a decade, each a whole number of steps of T). "
              "Dashed: each solver's truncation error C dt^p (its declared order p, C fitted on the falling arm); "
              "thick grey: rounding of machine epsilon of the state once a step, added up as a random walk, "
              "eps |s| sqrt(T/dt); thin grey dashed: added up in the worst case, eps |s| T/dt. Truncation and "
              "walk are least together at dt* = (eps |s| sqrt(T)/(2 p C))^(1/(p+1/2)), the predicted least dt. " +
              v_sentence(t) + "." + coincidence_sentence(curves_of(t, "solver", "dt", "error"));
  Panel p;
  p.x = {.label = "step size dt (" + make_scene(s.scene)->time_unit() + ")", .scale = Scale::log};
  p.y = {.label = "error at T, max norm", .scale = Scale::log};
  if (std::isfinite(lowest)) p.y.min = lowest / 30, p.y.max = highest * 10;
  for (const auto& solver : solvers) {
    Look data = solver_look(solver);
    data.point_size = 1.2;
    p.series.push_back({.title = solver, .mark = Mark::line_and_points, .look = data, .where = {{"solver", solver}},
                        .x = "dt", .y = "error"});
  }
  for (const auto& solver : solvers) {  // the solvers with a truncation line: a legend entry needs points
    const auto records = t.records();
    if (std::none_of(records.begin(), records.end(), [&](const CsvRecord& r) {
          return r.text("solver") == solver && r.text("truncation_line") != missing_value;
        }))
      continue;
    Look dashed = solver_look(solver);
    dashed.dash = 2;
    p.series.push_back({.title = solver + ": C dt^p", .look = dashed, .where = {{"solver", solver}}, .x = "dt",
                        .y = "truncation_line"});
  }
  Look walk = reference_look(), worst = reference_look();
  walk.width = 4, walk.dash = 1;
  worst.width = 1.5;
  // The rounding lines depend on the state's scale and T alone: drawn from the first solver's rows.
  p.series.push_back({.title = "rounding, random walk eps |s| sqrt(T/dt)", .look = walk,
                      .where = {{"solver", solvers.front()}}, .x = "dt", .y = "rounding_walk"});
  p.series.push_back({.title = "rounding, worst case eps |s| T/dt", .look = worst,
                      .where = {{"solver", solvers.front()}}, .x = "dt", .y = "rounding_bound"});
  f.panels = {p};
  return f;
}

std::vector<Figure> figures(const Tables& tables) { return figure_per_table(scenes(), tables, table_of, figure_of); }

}  // namespace

Experiment round_off_experiment() {
  return {"round-off", "Round-off: the V of the total error against dt",
          "The error at a fixed horizon as the step shrinks past where the truncation error stops "
          "falling: below some dt the rounding of each step adds up to more, and the error rises again. "
          "Scenes and solvers: " +
              declared_text(scenes(), [](const RoundOffScene& s) {
                return join_words(s.use.solvers) + ", dt " + format_number(s.use.dt_max) + " down to " +
                       format_number(s.use.dt_min) + ", T = " + s.use.horizon.text(*make_scene(s.scene));
              }) +
              " (quick: the first solver, down to a larger dt).",
          cases, figures};
}

}  // namespace solverlab
