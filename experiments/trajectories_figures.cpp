// The trajectories experiment's figures as descriptions (experiments/figure.h), from the tables
// trajectories_experiment.cpp writes: a grid of one panel per solver on the same axes with one
// key for the grid (the solvers' panels, the chains, the apex heights), and the phase error's
// single log-log panel. Every number a caption or title states is computed from the table.
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/bouncing_ball_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/grid_size.h"
#include "experiments/lab_link.h"
#include "experiments/metrics/phase_error.h"
#include "experiments/trajectories.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

constexpr int figure_width = 1100, grid_columns = 3;
constexpr int title_px = 60, key_px = 70;  // the figure's title band and the shared key's strip below

// The grey curve beneath every panel: thick and solid, so the solver's curve reads over it.
Look grey_curve() {
  Look l = reference_look();
  l.width = 4;
  l.dash = 1;
  return l;
}

// The extent of some points, and the axis range that shows it with a margin.
struct Extent {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};
Axis axis_over(const std::string& label, Extent e, double margin) {
  if (e.empty()) e.add(-1), e.add(1);
  const double pad = margin * (e.hi - e.lo) + 1e-9;
  return {.label = label, .min = std::stod(format_significant(e.lo - pad, 3)),
          .max = std::stod(format_significant(e.hi + pad, 3))};
}

// A grid of one panel per solver: `columns` a row, the key shared below.
void as_grid(Figure& f, std::vector<Panel> panels) {
  for (auto& p : panels) p.key = KeyPlace::below;
  f.columns = std::min<int>(grid_columns, std::max<int>(1, int(panels.size())));
  f.shared_key = true;
  f.width = figure_width;
  const int rows = int((panels.size() + size_t(f.columns) - 1) / size_t(f.columns));
  f.height = title_px + key_px +
             rows * (panels.empty() ? 0 : grid_cell_height(panels.front(), double(figure_width) / f.columns, 210, 80));
  f.panels = std::move(panels);
}

Series from_rows(const std::string& title, Mark mark, Look look, std::vector<RowFilter> where, const std::string& x,
                 const std::string& y) {
  return {.title = title, .mark = mark, .look = look, .where = std::move(where), .x = x, .y = y};
}

// " Stopped early (the curve ends at a black dot): a at t = 1.2 (why); b ...." or that every
// run reached T.
std::string stop_sentence(const std::vector<CsvRecord>& last, const std::string& t_end) {
  std::string text;
  for (const auto& r : last)
    if (!r.text("failure").empty())
      text += (text.empty() ? "" : "; ") + r.text("solver") + " at t = " +
              csv_significant(r.text("failure_time"), 3) + " (" + r.text("failure") + ")";
  return text.empty() ? " Every run reached T = " + t_end + "."
                      : " Stopped early (the curve ends at a black dot): " + text + ".";
}

// The solvers' curves as drawn (the grey curve left out: it is beneath every panel).
std::vector<Curve> solver_curves(const CsvTable& t, const PhaseScene& s) {
  auto curves = curves_of(t, "solver", s.a, s.b);
  std::erase_if(curves, [&](const Curve& c) { return c.name == reference_name(s); });
  return curves;
}

std::vector<std::string> solvers_in(const CsvTable& t, const std::string& except) {
  auto all = distinct(t, "solver");
  std::erase(all, except);
  return all;
}

Figure phase_figure(const PhaseScene& s, const CsvTable& t) {
  const auto problem = make_scene(s.scene);
  const std::string ref = reference_name(s);
  double t_end = 0;
  Extent ea, eb;
  for (const auto& r : t.records())
    if (r.text("solver") == ref) t_end = std::max(t_end, r.number("t")), ea.add(r.number(s.a)), eb.add(r.number(s.b));
  // The horizon run, in the unit the scene declares it in (periods or time).
  const auto period = problem->period();
  const std::string periods = s.portrait.full.periods > 0 && period
                                  ? Span{.periods = t_end / period->value}.text(*problem)
                                  : Span{.time = t_end}.text(*problem);
  const auto last = last_row_per(t, "solver");
  const Axis x = axis_over(s.portrait.a_label, ea, 0.15), y = axis_over(s.portrait.b_label, eb, 0.15);
  std::vector<Panel> panels;
  for (const auto& r : last) {
    const std::string solver = r.text("solver");
    if (solver == ref) continue;
    // One solver a panel: its colour and point say which; a dashed or dotted line drawn over
    // many turns would read as hatching, so every panel's line is solid.
    Look look = solver_look(solver);
    look.dash = 1;
    if (s.portrait.points) look.point_size = 0.5;
    Panel p{.title = solver, .x = x, .y = y, .equal_aspect = s.portrait.equal_scale};
    p.series.push_back(from_rows(ref == "exact" ? "exact solution" : "reference", Mark::line, grey_curve(),
                                 {{"solver", ref}}, s.a, s.b));
    p.series.push_back(from_rows(solver, s.portrait.points ? Mark::line_and_points : Mark::line, look,
                                 {{"solver", solver}}, s.a, s.b));
    if (!r.text("failure").empty()) {
      const std::string when = "t = " + csv_significant(r.text("failure_time"), 3);
      p.title += " (stopped at " + when + ")";
      p.series.push_back({.title = "run stopped", .mark = Mark::points, .look = highlight_look(),
                          .points = {{r.number(s.a), r.number(s.b)}}});
    }
    panels.push_back(std::move(p));
  }
  std::string distances;
  for (const auto& r : last) {
    if (r.text("solver") == ref) continue;
    const double d = std::hypot(r.number(s.a) - r.number(s.a + "_ref"), r.number(s.b) - r.number(s.b + "_ref"));
    distances += (distances.empty() ? "" : "; ") + r.text("solver") + " " + format_significant(d, 2);
  }
  Figure f;
  f.name = s.name;
  f.table = s.name;
  f.title = std::string(s.portrait.in_space ? "Paths" : "Phase portraits") + " (" + s.a + ", " + s.b + ") on " +
            s.scene.label() + ", dt = " + s.dt_label + ", over " + periods + ": one panel per solver";
  f.caption = "Each panel: one solver's (" + s.a + ", " + s.b + ") in its colour over the " +
              (s.exact ? "exact solution" : "reference (" + reference_words() + ")") +
              " in thick grey, on the same axes and scale in every panel. Fixed-step solvers at dt = " + s.dt_label +
              adaptive_words() + ", sampled every dt." + stop_sentence(last, format_significant(t_end, 4)) +
              " Distance from the grey curve's point at the same time, in the drawn coordinates, at the last "
              "drawn time: " + distances + "." + coincidence_sentence(solver_curves(t, s));
  as_grid(f, std::move(panels));
  f.lab = lab_link(s.scene.problem, s.scene.settings, solvers_in(t, ref), s.dt, t_end);
  return f;
}

Figure snapshots_figure(const ChainScene& c, const CsvTable& t) {
  const auto chain = make_scene(c.scene);
  const std::string dt = c.use.dt.text(*chain), masses = std::to_string(chain->position_count() / 2);
  Extent ex, ey;
  std::vector<std::string> instants;  // index -> time, from the reference's rows
  for (const auto& r : t.records()) {
    if (r.text("solver") != "reference") continue;
    ex.add(r.number("x")), ey.add(r.number("y"));
    const size_t i = size_t(r.number("instant"));
    if (instants.size() <= i) instants.resize(i + 1, csv_significant(r.text("t"), 3));
  }
  const Axis x = axis_over("x (m)", ex, 0.08), y = axis_over("y (m)", ey, 0.08);
  const auto last = last_row_per(t, "solver");
  std::vector<Panel> panels;
  for (const auto& r : last) {
    const std::string solver = r.text("solver");
    if (solver == "reference") continue;
    Panel p{.title = solver, .x = x, .y = y, .equal_aspect = true};
    // The reference's chains beneath, one curve an instant (named once, for the key).
    for (size_t i = 0; i < instants.size(); ++i)
      p.series.push_back(from_rows(i ? "" : "reference", Mark::line, grey_curve(),
                                   {{"solver", "reference"}, {"instant", std::to_string(i)}}, "x", "y"));
    for (size_t i = 0; i < instants.size(); ++i) {
      bool drawn = false;
      for (const auto& q : t.records()) drawn = drawn || (q.text("solver") == solver && q.number("instant") == double(i));
      if (!drawn) continue;  // after the run stopped
      Look look = slot_look(int(i));
      look.dash = 1;
      look.point_size = 0.5;
      p.series.push_back(from_rows("t = " + instants[i], Mark::line_and_points, look,
                                   {{"solver", solver}, {"instant", std::to_string(i)}}, "x", "y"));
    }
    if (!r.text("failure").empty()) p.title += " (stopped at t = " + csv_significant(r.text("failure_time"), 3) + ")";
    panels.push_back(std::move(p));
  }
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = c.scene.label() + " at t = " + join_words(instants) + ", dt = " + dt + ": one panel per solver";
  f.caption = "Each panel: one solver's chain (the anchor at the origin and the " + masses + " masses) at each instant in the "
              "instant's colour, over the reference's chains (" + reference_words() + ") in thick grey, "
              "on the same axes and scale in every panel. "
              "Fixed-step solvers at dt = " + dt + adaptive_words() + ". A run that stopped has no chain after it." +
              stop_sentence(last, instants.empty() ? "?" : instants.back());
  as_grid(f, std::move(panels));
  f.lab = lab_link(c.scene.problem, c.scene.settings, solvers_in(t, "reference"), c.use.dt.in_time(*chain),
                   c.use.spacing * (c.use.instants - 1));
  return f;
}

std::string slope_text(double slope) { return std::isfinite(slope) ? format_significant(slope, 3) : "n/a"; }

// "velocity-verlet and odeint-mclachlan4": the runs' solvers that are (or are not) symplectic.
std::string solvers_where(const std::vector<PhaseErrorRun>& runs, bool symplectic) {
  std::vector<std::string> names;
  for (const auto& r : runs)
    if (r.symplectic == symplectic) names.push_back(r.solver);
  return join_words(names);
}

Figure phase_error_figure(const std::vector<PhaseErrorRun>& runs, const CsvTable& t) {
  double orbits = 0;
  for (const auto& r : t.records()) orbits = std::max(orbits, r.number("orbit"));
  const double fit_from = orbits / 10;
  Panel panel{.x = {.label = "t (orbits)", .scale = Scale::log}, .y = {.label = "|phase error Δλ| (rad)", .scale = Scale::log}};
  std::string slopes, sign_changes;
  for (const auto& solver : distinct(t, "solver")) {
    std::vector<std::pair<double, double>> points;
    std::string per_orbit;
    Series series{.mark = Mark::line_and_points, .look = solver_look(solver)};
    series.look.width = 2;
    series.marker_every = 8;  // ~100 samples a curve: markers on each would merge into a band
    for (const auto& r : t.records())
      if (r.text("solver") == solver) {
        const double orbit = r.number("orbit"), error = r.number("phase_error");
        // Where a linear and a quadratic part of opposite signs cancel, |Δλ| dips to 0.
        if (!points.empty() && error * points.back().second < 0)
          sign_changes += (sign_changes.empty() ? "" : "; ") + solver + " between orbits " +
                          format_significant(points.back().first, 3) + " and " + format_significant(orbit, 3);
        points.emplace_back(orbit, error);
        series.points.push_back({orbit, std::abs(error)});
        per_orbit = r.text("steps_per_orbit");
      }
    const std::string slope = slope_text(loglog_slope(points, fit_from));
    series.title = solver + " (dt = 2π/" + per_orbit + "): slope " + slope;
    slopes += (slopes.empty() ? "" : "; ") + solver + " " + slope;
    panel.series.push_back(std::move(series));
  }
  std::string per_order;
  for (const auto& [order, steps] : runs.front().study.order_steps) {
    std::vector<std::string> names;
    for (const auto& r : runs)
      if (r.order == order) names.push_back(r.solver);
    per_order += (per_order.empty() ? "" : ", ") + std::string("order ") + std::to_string(order) + " (" +
                 join_words(names) + ") at " + std::to_string(steps) + " steps an orbit";
  }
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = "Phase error against time on " + runs.front().scene.label() + ", symplectic against non-symplectic";
  f.caption = "|Δλ|: the numerical moon's mean longitude (argument of pericentre plus mean anomaly, from "
              "its position and velocity) minus the exact one, n t, both unwrapped, at whole orbits; log-log. " +
              per_order + ". Least-squares slopes of log |Δλ| "
              "against log t over the last decade (orbit >= " + format_significant(fit_from, 3) + "): " + slopes +
              ". Geometric integration (Hairer, Lubich & Wanner, I.2 and X.3) predicts 1 (linear growth) for the "
              "symplectic " + solvers_where(runs, true) + " and 2 (quadratic) for " + solvers_where(runs, false) + "." +
              (sign_changes.empty() ? std::string(" No curve changes sign.")
                                    : " Δλ changes sign (|Δλ| dips towards 0) for " + sign_changes + ".") +
              stop_sentence(last_row_per(t, "solver"), format_significant(orbits, 3) + " orbits");
  panel.key = KeyPlace::below;  // its long legend texts beside the plot would take a third of its width
  f.panels = {std::move(panel)};
  return f;
}

// Per solver and contact rule, from the figure's rows: the flights it made before the horizon
// and the largest relative apex error over the scored impacts (as the bounce table scores them).
std::string apex_sentence(const CsvTable& t) {
  std::string text;
  for (const auto& solver : distinct(t, "solver")) {
    std::string parts;
    for (const auto& contact : contact_rules) {
      int flights = 0;
      double worst = 0;
      bool ran = false;
      for (const auto& r : t.records()) {
        if (r.text("solver") != solver || r.text("contact") != contact) continue;
        ran = true;
        if (r.text("k") == "0") continue;
        ++flights;
        if (r.number("k") <= scored_impacts) worst = std::max(worst, std::abs(r.number("apex") / r.number("apex_exact") - 1));
      }
      if (!ran) continue;
      parts += (parts.empty() ? "" : ", ") + contact + " " + std::to_string(flights) + " flights, " +
               (flights ? format_significant(100 * worst, 2) + " %" : std::string("no apex"));
    }
    text += (text.empty() ? "" : "; ") + solver + " (" + parts + ")";
  }
  return text;
}

// The course's contacts: the solver's own look; event contacts: the same colour dash-dotted
// with open points.
Look contact_look(const std::string& solver, const std::string& contact) {
  Look l = solver_look(solver);
  l.dash = contact == "course" ? 1 : 4;
  l.point = contact == "course" ? 7 : 6;
  l.point_size = contact == "course" ? 0.6 : 0.8;
  return l;
}

Figure apex_figure(const BounceScene& b, const CsvTable& t) {
  const auto ball = ball_of(b, "course");
  const BallLaw law = ball_law(*ball);
  const int drawn = std::max(2, law.impacts_until_rest() - 1);  // the exact law's flights before rest
  const double dt = b.use.dts.front(), lowest = law.apex(drawn);
  const Axis x{.label = "impact k", .min = 0.5, .max = drawn + 0.5, .tic_step = drawn > 12 ? 2.0 : 1.0};
  const Axis y{.label = "apex after impact k (m)", .scale = Scale::log,
               .min = std::stod(format_significant(lowest / 4, 2)), .max = std::stod(format_significant(3 * law.height, 2))};
  std::vector<Panel> panels;
  for (const auto& solver : distinct(t, "solver")) {
    Panel p{.title = solver, .x = x, .y = y};
    // The law's apexes, from the first run's rows (every row carries them): h e^(2k) drag-free.
    if (!t.rows.empty())
      p.series.push_back(from_rows("exact apex", Mark::line, grey_curve(),
                                   {{"solver", t.row(0).text("solver")}, {"contact", t.row(0).text("contact")}}, "k",
                                   "apex_exact"));
    for (const auto& contact : contacts_of(solver))
      p.series.push_back(from_rows(contact + " contacts", Mark::line_and_points, contact_look(solver, contact),
                                   {{"solver", solver}, {"contact", contact}}, "k", "apex"));
    panels.push_back(std::move(p));
  }
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = "Apex heights on " + study_scene(b).label() + ", dt = " + format_significant(dt, 3) + " s: one panel per solver";
  f.caption = "Each panel: one solver's highest point of each flight (after impact k, up to impact k + 1), read off "
              "its state every step, over the exact law's (thick grey, h = " + format_significant(law.height, 3) +
              " m, e = " + format_significant(law.restitution, 3) +
              (law.drag > 0 ? ", linear drag k = " + format_significant(law.drag, 3) +
                                  " 1/s: u/k - (g/k^2) ln(1 + k u/g) after an impact at speed u"
                            : ": h e^(2k)") + "), on the same axes in every panel; log scale. Solid, filled points: "
              "the course's contacts (the state repaired after the step that crossed the floor); dash-dotted, open "
              "points: event contacts (the crossing located inside the step). An adaptive solver locates every "
              "crossing whatever the rule, so it runs once. Sampling every dt misses a top by at most g dt^2/8 = " +
              format_significant(law.gravity * dt * dt / 8, 2) + " m. Flights before T = " +
              b.use.horizon.text(*ball) + " and the largest relative apex error over impacts 1.." +
              std::to_string(scored_impacts) + ": " + apex_sentence(t) + ".";
  as_grid(f, std::move(panels));
  auto settings = study_scene(b).settings;
  settings.push_back("contact=course");  // the lab replays the course's contacts
  f.lab = lab_link(b.scene.problem, settings, distinct(t, "solver"), dt, b.use.horizon.in_time(*ball));
  return f;
}

}  // namespace

std::vector<Figure> trajectories_figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& s : phase_scenes())
    if (auto it = tables.find(s.name); it != tables.end()) all.push_back(phase_figure(s, it->second));
  for (const auto& c : chain_scenes())
    if (auto it = tables.find("snapshots-" + c.scene.table_name()); it != tables.end())
      all.push_back(snapshots_figure(c, it->second));
  std::map<std::string, std::vector<PhaseErrorRun>> by_table;
  for (const auto& r : phase_error_runs()) by_table[r.table].push_back(r);
  for (const auto& [name, runs] : by_table)
    if (auto it = tables.find(name); it != tables.end()) all.push_back(phase_error_figure(runs, it->second));
  for (const auto& b : bounce_scenes())
    if (auto it = tables.find("trajectory-" + b.scene.table_name()); it != tables.end())
      all.push_back(apex_figure(b, it->second));
  return all;
}

}  // namespace solverlab
