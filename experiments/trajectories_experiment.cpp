// trajectories — what each solver's motion looks like (issue 15, item 1): one figure per
// scene, one small panel per solver with the same axes and scale in every panel, the exact
// solution (kepler, harmonic) or a tight reference (spring-pendulum: odeint-rkf78 at
// rtol = atol = 1e-13, the suite's truth, experiments/metrics/truth.h) in thick grey beneath.
//   trajectory-<problem> / phase-<problem>  every scene that declares a portrait
//                           (problems/suite_use.h): the two coordinates it names, at its
//                           step, over its horizon (quick and full);
//   snapshots-<problem>     every scene that declares chain snapshots: the chain at a few
//                           instants;
//   trajectory-<problem>    every scene that declares bounces: the apex of each flight
//                           against the exact law h e^(2k), course and event contacts;
//   phase-error-<problem>   every scene that declares a phase-error study (kepler): the
//                           along-track (phase) error against time, log-log, for a symplectic
//                           and a non-symplectic explicit one-step method of each declared
//                           order (velocity-verlet and midpoint at 2000 steps an orbit,
//                           odeint-mclachlan4 and rk4 at 400), 10^4 orbits (quick 10^3),
//                           with fitted slopes (experiments/metrics/phase_error.h: theory
//                           predicts 1 and 2).
// The panels are the solvers that declare SolverProperties::trajectory_panel.
// The step sizes are chosen so that the differences are visible in a panel: at 200 steps an
// orbit the explicit and implicit Euler orbits leave the ellipse within a few orbits while
// the symplectic ones precess about it. odeint-dopri5 is adaptive: rtol = atol = 1e-6, its
// state sampled every dt. A run stops at a blow-up (|s| above 1e12 (1 + |s0|), relative
// energy error above 1e6, a failed step): its curve ends at a black dot and the panel's
// title says when. Every number a caption states is computed from the table.
#include <algorithm>
#include <map>
#include <cmath>
#include <numbers>

#include "experiments/bouncing_ball_helpers.h"
#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/metrics/phase_error.h"
#include "experiments/metrics/truth.h"
#include "experiments/panel_grid.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

constexpr double adaptive_tol = 1e-6;
constexpr long max_rows_per_run = 1200;  // ~100 points an orbit: smooth, and quick to draw
const std::string grey = "lc rgb '#bbbbbb'";

// A scene drawn in panels: two coordinates of its state against each other, as the scene
// declares them (problems/suite_use.h, Portrait).
struct PhaseScene {
  std::string name;  // figure and table: "trajectory-<problem>" for a path in space, else "phase-<problem>"
  Scene scene;
  Portrait portrait;
  double dt = 0;
  std::string dt_label;
  double t_quick = 0, t_full = 0;
  std::string a, b;  // the drawn coordinates' columns
  bool exact = true;  // the grey curve is the exact solution (else the reference)
};

std::vector<PhaseScene> phase_scenes() {
  std::vector<PhaseScene> all;
  for (const auto& d : declared_scenes(&SuiteUse::portrait)) {
    const auto p = make_scene(d.scene);
    const Portrait& v = d.use;
    all.push_back({std::string(v.in_space ? "trajectory-" : "phase-") + d.scene.table_name(), d.scene, v,
                   v.dt.in_time(*p), v.dt.text(*p), v.quick.in_time(*p), v.full.in_time(*p), v.a, v.b,
                   p->has_exact()});
  }
  return all;
}

// The drawn coordinates of a state.
std::pair<double, double> coordinates(const PhaseScene& scene, const Problem& p, const State& s) {
  if (scene.portrait.coordinates) return scene.portrait.coordinates(p, s);
  return {s[0], s[1]};
}

std::string reference_name(const PhaseScene& s) { return s.exact ? "exact" : "reference"; }

std::string spec_of(const std::string& solver) {
  return make_solver(solver)->is_adaptive()
             ? solver + ":rtol=" + format_number(adaptive_tol) + ",atol=" + format_number(adaptive_tol)
             : solver;
}
std::string reference_spec() {
  return truth_solver(TruthRole::reference) + ":rtol=" + format_number(truth_tolerance) +
         ",atol=" + format_number(truth_tolerance);
}
// "odeint-rkf78 at rtol = atol = 1e-13": the tight reference, as captions name it.
std::string reference_words() {
  return truth_solver(TruthRole::reference) + " at rtol = atol = " + format_number(truth_tolerance);
}
// "; odeint-dopri5 adaptive at rtol = atol = 1e-06": the panels' adaptive solvers, for captions.
std::string adaptive_words() {
  std::vector<std::string> adaptive;
  for (const auto& s : trajectory_panel_solvers())
    if (make_solver(s)->is_adaptive()) adaptive.push_back(s);
  return adaptive.empty() ? "" : "; " + join_words(adaptive) + " adaptive at rtol = atol = " + format_number(adaptive_tol);
}

CsvRow phase_header(const PhaseScene& s) {
  return {"solver", "dt", "t", s.a, s.b, s.a + "_ref", s.b + "_ref", "failure", "failure_time"};
}

// The rows of one solver (or of the grey curve: solver = "exact" / "reference"), each with
// the grey curve's coordinates at the same time; the failure on the run's last row.
std::vector<CsvRow> phase_rows(const PhaseScene& s, const std::string& solver, bool quick) {
  auto p = make_problem(s.scene.problem, s.scene.settings);
  const double t_end = quick ? s.t_quick : s.t_full;
  const long every = std::max(1L, (std::lround(t_end / s.dt) + max_rows_per_run - 1) / max_rows_per_run);
  const bool grey_curve = solver == reference_name(s);
  const Track ref = s.exact ? Track{} : track(*p, reference_spec(), s.dt, t_end, 1);
  Track tr;
  if (!grey_curve) tr = track(*p, spec_of(solver), s.dt, t_end, every);
  else if (!s.exact) tr = ref;
  else  // the exact solution at the solvers' sample times
    for (long step = 0; step <= std::lround(t_end / s.dt); step += every)
      tr.steps.push_back(step), tr.t.push_back(double(step) * s.dt), tr.s.emplace_back();
  std::vector<CsvRow> rows;
  State exact;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const State* truth = &exact;
    if (s.exact) p->exact(tr.t[i], exact);
    else truth = &ref.s[std::min(size_t(tr.steps[i]), ref.s.size() - 1)];
    const auto [a, b] = coordinates(s, *p, grey_curve ? *truth : tr.s[i]);
    const auto [ra, rb] = coordinates(s, *p, *truth);
    const bool last = i + 1 == tr.t.size();
    rows.push_back({solver, csv_number(s.dt), csv_number(tr.t[i]), csv_number(a), csv_number(b), csv_number(ra),
                    csv_number(rb), last ? tr.run.failure : "",
                    last && tr.run.failed ? csv_number(tr.run.failure_time) : missing_value});
  }
  return rows;
}

// Phase error (a scene that declares it, problems/suite_use.h): per declared order, a
// symplectic and a non-symplectic explicit one-step solver of that order, chosen from their
// properties (velocity-verlet and midpoint, odeint-mclachlan4 and rk4), at its steps a period.
struct PhaseErrorRun {
  Scene scene;
  std::string table;  // "phase-error-<scene>"
  PhaseErrorStudy study;
  std::string solver;
  int order, steps_per_orbit;
  bool symplectic;
};
std::vector<PhaseErrorRun> phase_error_runs() {
  std::vector<PhaseErrorRun> all;
  for (const auto& d : declared_scenes(&SuiteUse::phase_error)) {
    const auto p = make_scene(d.scene);
    for (const auto& [order, steps] : d.use.order_steps)
      for (bool symplectic : {true, false})
        if (auto s = first_explicit_one_step(*p, order, symplectic); !s.empty())
          all.push_back({d.scene, "phase-error-" + d.scene.table_name(), d.use, s, order, steps, symplectic});
  }
  return all;
}
const CsvRow phase_error_header = {"solver", "steps_per_orbit", "dt", "orbit", "t", "phase_error", "failure"};

std::vector<CsvRow> phase_error_rows(const PhaseErrorRun& r, bool quick) {
  auto kepler = make_scene(r.scene);
  const long orbits = quick ? r.study.periods_quick : r.study.periods_full;
  const PhaseTrace tr = kepler_phase_error(*kepler, r.solver, r.steps_per_orbit, orbits, r.study.samples);
  std::vector<CsvRow> rows;
  const double dt = kepler->period()->value / r.steps_per_orbit;
  for (size_t i = 0; i < tr.points.size(); ++i)
    rows.push_back({r.solver, std::to_string(r.steps_per_orbit), csv_number(dt), std::to_string(tr.points[i].orbit),
                    csv_number(tr.points[i].t), csv_number(tr.points[i].error),
                    i + 1 == tr.points.size() ? tr.run.failure : ""});
  return rows;
}

// Chain snapshots (a scene that declares them, problems/suite_use.h): the chain (the anchor at
// the origin and the masses, the state's positions as (x, y) pairs) at a few instants, per
// solver, over the tight reference's chains in grey. A run that blows up stops its chains there.
using ChainScene = Declared<Snapshots>;
std::vector<ChainScene> chain_scenes() { return declared_scenes(&SuiteUse::snapshots); }
const CsvRow snapshot_header = {"solver", "instant", "t", "mass", "x", "y", "failure", "failure_time"};

std::vector<CsvRow> snapshot_rows(const ChainScene& c, const std::string& solver) {
  auto rope = make_scene(c.scene);
  const int n = rope->position_count() / 2;
  const bool reference = solver == "reference";
  const double dt = c.use.dt.in_time(*rope), t_end = c.use.spacing * (c.use.instants - 1);
  const long per_instant = std::lround(c.use.spacing / dt);
  // The reference's output interval is the instants' spacing; a solver's states every step.
  const Track tr = reference ? track(*rope, reference_spec(), c.use.spacing, t_end, 1)
                             : track(*rope, spec_of(solver), dt, t_end, 1);
  const long stride = reference ? 1 : per_instant;
  std::vector<CsvRow> rows;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    if (tr.steps[i] % stride != 0 || (tr.run.failed && i + 1 == tr.t.size())) continue;  // not an instant
    const std::string instant = std::to_string(tr.steps[i] / stride);
    for (int m = 0; m <= n; ++m)  // mass 0: the anchor at the origin
      rows.push_back({solver, instant, csv_number(tr.t[i]), std::to_string(m),
                      csv_number(m ? tr.s[i][2 * (m - 1)] : 0.0), csv_number(m ? tr.s[i][2 * (m - 1) + 1] : 0.0), "",
                      missing_value});
    // The grey chains are one curve: a row of mass -1 (drawn as nothing) ends each one.
    if (reference) rows.push_back({solver, instant, csv_number(tr.t[i]), "-1", "0", "0", "", missing_value});
  }
  if (tr.run.failed && !rows.empty()) {
    rows.back()[6] = tr.run.failure;
    rows.back()[7] = csv_number(tr.run.failure_time);
  }
  return rows;
}

// The grey curve's series, then the panel solvers that can run on the scene.
std::vector<std::string> series_for(const Scene& scene, const std::string& grey_curve) {
  const auto fits = solvers_for(*make_scene(scene), SolverKind::any);
  std::vector<std::string> series = {grey_curve};
  for (const auto& s : trajectory_panel_solvers())
    if (std::find(fits.begin(), fits.end(), s) != fits.end()) series.push_back(s);
  return series;
}

// Apex heights (a scene that declares bounces): per panel solver and contact rule, the highest
// point of each flight against the exact law h e^(2k), at the study's coarse step. An adaptive
// solver locates every crossing whatever the contact rule says: it runs once, with events.
using BounceScene = Declared<BounceStudy>;
std::vector<BounceScene> bounce_scenes() { return declared_scenes(&SuiteUse::bounces); }
const CsvRow apex_header = {"solver", "contact", "dt", "k", "apex", "apex_exact", "failure"};
const std::vector<std::string> contact_rules = {"course", "event"};

std::vector<std::string> contacts_of(const std::string& solver) {
  return make_solver(solver)->is_adaptive() ? std::vector<std::string>{"event"} : contact_rules;
}
// The scene with the study's settings: "bouncing-ball vx0=0 drag=0".
Scene study_scene(const BounceScene& b) {
  Scene s = b.scene;
  s.settings.insert(s.settings.end(), b.use.settings.begin(), b.use.settings.end());
  return s;
}
std::unique_ptr<Problem> ball_of(const BounceScene& b, const std::string& contact) {
  std::vector<std::string> settings = study_scene(b).settings;
  settings.push_back("contact=" + contact);
  return make_problem(b.scene.problem, settings);
}
std::vector<std::string> apex_solvers(const BounceScene& b) {
  const auto fits = solvers_for(*ball_of(b, "course"), SolverKind::any);
  std::vector<std::string> out;
  for (const auto& s : trajectory_panel_solvers())
    if (std::find(fits.begin(), fits.end(), s) != fits.end()) out.push_back(s);
  return out;
}

// A run's apexes; a run with none is one row with k = 0 (a point, not a gap).
std::vector<CsvRow> apex_rows(const BounceScene& b, const std::string& solver, const std::string& contact) {
  const auto ball = ball_of(b, contact);
  const double dt = b.use.dts.front();
  const Track tr = track(*ball, spec_of(solver), dt, b.use.horizon.in_time(*ball), 1);
  std::vector<CsvRow> rows;
  for (const Apex& a : apex_heights(ball_law(*ball), tr))
    rows.push_back({solver, contact, csv_number(dt), std::to_string(a.k), csv_number(a.height),
                    csv_number(a.height_exact), ""});
  if (rows.empty()) rows.push_back({solver, contact, csv_number(dt), "0", missing_value, missing_value, ""});
  rows.back().back() = tr.run.failure;
  return rows;
}

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  const bool quick = config.quick;
  for (const auto& s : phase_scenes())
    for (const auto& solver : series_for(s.scene, reference_name(s)))
      all.push_back({"trajectories/" + s.name + "/" + solver, s.name, phase_header(s),
                     [s, solver, quick] { return phase_rows(s, solver, quick); }});
  for (const auto& c : chain_scenes()) {
    const std::string name = "snapshots-" + c.scene.table_name();
    for (const auto& solver : series_for(c.scene, "reference"))
      all.push_back({"trajectories/" + name + "/" + solver, name, snapshot_header,
                     [c, solver] { return snapshot_rows(c, solver); }});
  }
  for (const auto& r : phase_error_runs())
    all.push_back({"trajectories/" + r.table + "/" + r.solver, r.table, phase_error_header,
                   [r, quick] { return phase_error_rows(r, quick); }});
  for (const auto& b : bounce_scenes()) {
    const std::string name = "trajectory-" + b.scene.table_name();
    for (const auto& solver : apex_solvers(b))
      for (const auto& contact : contacts_of(solver))
        all.push_back({"trajectories/" + name + "/" + solver + "/" + contact, name, apex_header,
                       [b, solver, contact] { return apex_rows(b, solver, contact); }});
  }
  return all;
}

// ---- figures -------------------------------------------------------------------------

// " Stopped early (the curve ends at the black dot): a at t = 1.2 (why); b ...." or that
// every run reached T.
std::string stop_sentence(const std::vector<CsvRecord>& last, const std::string& t_end) {
  std::string text;
  for (const auto& r : last)
    if (!r.text("failure").empty())
      text += (text.empty() ? "" : "; ") + r.text("solver") + " at t = " +
              csv_significant(r.text("failure_time"), 3) + " (" + r.text("failure") + ")";
  return text.empty() ? " Every run reached T = " + t_end + "."
                      : " Stopped early (the curve ends at a black dot): " + text + ".";
}

// The window every panel shows: the grey curve's extent, padded, with room above it for the key.
std::string ranges(const CsvTable& t, const PhaseScene& s) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const auto& r : t.records())
    if (r.text("solver") == reference_name(s))
      for (int k = 0; k < 2; ++k) {
        const double v = r.number(k ? s.b : s.a);
        lo[k] = std::min(lo[k], v), hi[k] = std::max(hi[k], v);
      }
  std::string out;
  for (int k = 0; k < 2; ++k) {
    const double pad = 0.15 * (hi[k] - lo[k]) + 1e-9, top = k ? 0.45 * (hi[k] - lo[k]) : pad;
    out += std::string("set ") + (k ? "y" : "x") + "range [" + format_significant(lo[k] - pad, 3) + ":" +
           format_significant(hi[k] + top, 3) + "]\n";
  }
  return out;
}

// The solvers' curves as drawn (the grey curve left out: it is beneath every panel).
std::vector<Curve> solver_curves(const CsvTable& t, const PhaseScene& s) {
  auto curves = curves_of(t, "solver", s.a, s.b);
  std::erase_if(curves, [&](const Curve& c) { return c.name == reference_name(s); });
  return curves;
}

Figure phase_figure(const PhaseScene& s, const CsvTable& t) {
  const auto problem = make_scene(s.scene);
  const std::string ref = reference_name(s), A = gnuplot_column(t, s.a), B = gnuplot_column(t, s.b), F = gnuplot_column(t, "failure");
  double t_end = 0;
  for (const auto& r : t.records())
    if (r.text("solver") == ref) t_end = std::max(t_end, r.number("t"));
  // The horizon run, in the unit the scene declares it in (periods or time).
  const auto period = problem->period();
  const std::string periods = s.portrait.full.periods > 0 && period
                                  ? Span{.periods = t_end / period->value}.text(*problem)
                                  : Span{.time = t_end}.text(*problem);
  const auto last = last_row_per(t, "solver");
  PanelGrid g;
  g.title = std::string(s.portrait.in_space ? "Paths" : "Phase portraits") + " (" + s.a + ", " + s.b + ") on " +
            s.scene.label() + ", dt = " + s.dt_label + ", over " + periods + ": one panel per solver";
  g.axes = ranges(t, s) + (s.portrait.equal_scale ? "set size ratio -1\n" : "") + "set xlabel " +
           gnuplot_quote(s.portrait.a_label) + " offset 0,0.5\nset ylabel " + gnuplot_quote(s.portrait.b_label) +
           " offset 1,0\n"
           "set key inside top left Left reverse nobox noopaque font ',9' samplen 1.5 spacing 0.9\n";
  g.columns = 3;
  g.panel_height = s.portrait.equal_scale ? 300 : 290;
  const std::string drawn = s.portrait.points ? "linespoints ps 0.5" : "lines";
  for (const auto& r : last) {
    const std::string solver = r.text("solver");
    if (solver == ref) continue;
    const std::string select = "strcol(1) eq " + gnuplot_quote(solver);
    // One solver a panel: its colour and point say which; a dashed or dotted line drawn over
    // many turns would read as hatching, so every panel's line is solid.
    LineStyle solid = solver_line(solver);
    solid.dash = 1;
    GridPanel p;
    p.title = solver;
    p.plot = "plot data using " + A + ":(strcol(1) eq " + gnuplot_quote(ref) + " ? $" + B + " : NaN) with lines lw 5 " +
             grey + " title " + gnuplot_quote(ref) + ", \\\n     data using " + A + ":(" + select + " ? $" + B +
             " : NaN) with " + drawn + " lw 1.5 " + (s.portrait.points ? gnuplot_style(solid) : "lc rgb '" + std::string(solid.colour) + "'") +
             " title " + gnuplot_quote(solver);
    if (!r.text("failure").empty()) {
      const std::string when = "t = " + csv_significant(r.text("failure_time"), 3);
      p.title += " (stopped at " + when + ")";
      p.plot += ", \\\n     data using " + A + ":(" + select + " && strcol(" + F + ") ne '' ? $" + B +
                " : NaN) with points pt 7 ps 1.3 lc rgb 'black' title " + gnuplot_quote("stopped, " + when);
    }
    g.panels.push_back(p);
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
  f.title = g.title;
  f.caption = "Each panel: one solver's (" + s.a + ", " + s.b + ") in its colour over the " +
              (s.exact ? "exact solution" : "reference (" + reference_words() + ")") +
              " in thick grey, on the same axes and scale in every panel. Fixed-step solvers at dt = " + s.dt_label +
              adaptive_words() + ", sampled every dt." +
              stop_sentence(last, format_significant(t_end, 4)) +
              " Distance from the grey curve's point at the same time, in the drawn coordinates, at the last "
              "drawn time: " + distances + "." + coincidence_sentence(solver_curves(t, s));
  f.script = panel_grid_script(g);
  f.height = panel_grid_height(g);
  return f;
}

Figure snapshots_figure(const ChainScene& c, const CsvTable& t) {
  const auto chain = make_scene(c.scene);
  const std::string dt = c.use.dt.text(*chain), masses = std::to_string(chain->position_count() / 2);
  const std::string X = gnuplot_column(t, "x"), Y = gnuplot_column(t, "y"), M = gnuplot_column(t, "mass"), I = gnuplot_column(t, "instant");
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  std::vector<std::string> instants;  // index -> time, from the reference's rows
  for (const auto& r : t.records()) {
    if (r.text("solver") != "reference" || r.number("mass") < 0) continue;
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], r.number(k ? "y" : "x")), hi[k] = std::max(hi[k], r.number(k ? "y" : "x"));
    const size_t i = size_t(r.number("instant"));
    if (instants.size() <= i) instants.resize(i + 1, csv_significant(r.text("t"), 3));
  }
  std::string window;
  for (int k = 0; k < 2; ++k) {
    const double pad = 0.08 * (hi[k] - lo[k]) + 1e-9;
    window += std::string("set ") + (k ? "y" : "x") + "range [" + format_significant(lo[k] - pad, 3) + ":" +
              format_significant(hi[k] + pad, 3) + "]\n";
  }
  PanelGrid g;
  g.columns = 3;
  g.panel_height = 260;
  g.title = c.scene.label() + " at t = " + join_words(instants) + ", dt = " + dt + ": one panel per solver";
  g.axes = window + "set size ratio -1\nset xlabel 'x (m)' offset 0,0.5\nset ylabel 'y (m)' offset 1,0\n"
           "set key outside right top nobox noopaque font ',9' samplen 1.5 spacing 0.9\n";
  const auto last = last_row_per(t, "solver");
  for (const auto& r : last) {
    const std::string solver = r.text("solver");
    if (solver == "reference") continue;
    GridPanel p;
    p.title = solver;
    p.plot = "plot data using " + X + ":(strcol(1) eq 'reference' && $" + M + " >= 0 ? $" + Y +
             " : NaN) with lines lw 5 " + grey + " title 'reference'";
    for (size_t i = 0; i < instants.size(); ++i) {
      bool drawn = false;
      for (const auto& q : t.records()) drawn = drawn || (q.text("solver") == solver && q.number("instant") == double(i));
      if (!drawn) continue;  // after the run stopped
      LineStyle line = palette_style(i);
      line.dash = 1;
      p.plot += ", \\\n     data using " + X + ":(strcol(1) eq " + gnuplot_quote(solver) + " && $" + I +
                " == " + std::to_string(i) + " ? $" + Y + " : NaN) with linespoints ps 0.5 lw 1.5 " +
                gnuplot_style(line) + " title " + gnuplot_quote("t = " + instants[i]);
    }
    if (!r.text("failure").empty()) p.title += " (stopped at t = " + csv_significant(r.text("failure_time"), 3) + ")";
    g.panels.push_back(p);
  }
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = g.title;
  f.caption = "Each panel: one solver's chain (the anchor at the origin and the " + masses + " masses) at each instant in the "
              "instant's colour, over the reference's chains (" + reference_words() + ") in thick grey, "
              "on the same axes and scale in every panel. "
              "Fixed-step solvers at dt = " + dt + adaptive_words() + ". A run that stopped has no chain after it." +
              stop_sentence(last, instants.empty() ? "?" : instants.back());
  f.script = panel_grid_script(g);
  f.height = panel_grid_height(g);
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
  std::string plot, slopes, sign_changes;
  for (const auto& solver : distinct(t, "solver")) {
    std::vector<std::pair<double, double>> points;
    std::string per_orbit;
    for (const auto& r : t.records())
      if (r.text("solver") == solver) {
        const double orbit = r.number("orbit"), error = r.number("phase_error");
        // Where a linear and a quadratic part of opposite signs cancel, |Δλ| dips to 0.
        if (!points.empty() && error * points.back().second < 0)
          sign_changes += (sign_changes.empty() ? "" : "; ") + solver + " between orbits " +
                          format_significant(points.back().first, 3) + " and " + format_significant(orbit, 3);
        points.emplace_back(orbit, error);
        per_orbit = r.text("steps_per_orbit");
      }
    const std::string slope = slope_text(loglog_slope(points, fit_from));
    const std::string title = solver + " (dt = 2π/" + per_orbit + "): slope " + slope;
    slopes += (slopes.empty() ? "" : "; ") + solver + " " + slope;
    plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "data using " + gnuplot_column(t, "orbit") + ":(strcol(1) eq " +
            gnuplot_quote(solver) + " ? abs($" + gnuplot_column(t, "phase_error") + ") : NaN) with linespoints pi 8 lw 2 " +
            solver_style(solver) + " title " + gnuplot_quote(title);
  }
  Figure f;
  std::string per_order;
  for (const auto& [order, steps] : runs.front().study.order_steps) {
    std::vector<std::string> names;
    for (const auto& r : runs)
      if (r.order == order) names.push_back(r.solver);
    per_order += (per_order.empty() ? "" : ", ") + std::string("order ") + std::to_string(order) + " (" +
                 join_words(names) + ") at " + std::to_string(steps) + " steps an orbit";
  }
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
  f.script = "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset xlabel 't (orbits)'\n"
             "set ylabel '|phase error Δλ| (rad)'\nset key inside top left box opaque font ',10'\n" + plot;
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
      for (const auto& r : t.records()) {
        if (r.text("solver") != solver || r.text("contact") != contact || r.text("k") == "0") continue;
        ++flights;
        if (r.number("k") <= scored_impacts)
          worst = std::max(worst, std::abs(r.number("apex") / r.number("apex_exact") - 1));
      }
      bool ran = false;
      for (const auto& r : t.records()) ran = ran || (r.text("solver") == solver && r.text("contact") == contact);
      if (!ran) continue;
      parts += (parts.empty() ? "" : ", ") + contact + " " + std::to_string(flights) + " flights, " +
               (flights ? format_significant(100 * worst, 2) + " %" : std::string("no apex"));
    }
    text += (text.empty() ? "" : "; ") + solver + " (" + parts + ")";
  }
  return text;
}

Figure apex_figure(const BounceScene& b, const CsvTable& t) {
  const auto ball = ball_of(b, "course");
  const BallLaw law = ball_law(*ball);
  const int drawn = std::max(2, law.impacts_until_rest() - 1);  // the exact law's flights before rest
  const double dt = b.use.dts.front(), lowest = law.apex(drawn);
  const std::string K = gnuplot_column(t, "k"), A = gnuplot_column(t, "apex"), C = gnuplot_column(t, "contact");
  PanelGrid g;
  g.columns = 3;
  g.panel_height = 280;
  g.title = "Apex heights on " + study_scene(b).label() + ", dt = " + format_number(dt) +
            " s: one panel per solver";
  g.axes = "set logscale y\nset format y '10^{%L}'\nset xrange [0.5:" + std::to_string(drawn) + ".5]\nset yrange [" +
           format_significant(lowest / 4, 2) + ":" + format_significant(3 * law.height, 2) +
           "]\nset xlabel 'impact k' offset 0,0.5\nset ylabel 'apex after impact k (m)' offset 1,0\n"
           "set key inside top right nobox noopaque font ',9' samplen 2 spacing 0.9\n";
  // The law's apexes, from the first run's rows (every row carries them): h e^(2k) drag-free.
  const std::string exact = t.rows.empty() ? std::string("NaN")
                            : "data using " + K + ":(strcol(1) eq " + gnuplot_quote(t.row(0).text("solver")) + " && strcol(" +
                                  C + ") eq " + gnuplot_quote(t.row(0).text("contact")) + " ? $" +
                                  gnuplot_column(t, "apex_exact") + " : NaN)";
  for (const auto& solver : distinct(t, "solver")) {
    const LineStyle line = solver_line(solver);
    const std::string colour = std::string("lc rgb '") + line.colour + "'";
    GridPanel p;
    p.title = solver;
    p.plot = "plot " + exact + " with lines lw 5 " + grey + " title 'exact apex'";
    for (const auto& contact : contacts_of(solver))
      p.plot += ", \\\n     data using " + K + ":(strcol(1) eq " + gnuplot_quote(solver) + " && strcol(" + C + ") eq " +
                gnuplot_quote(contact) + " ? $" + A + " : NaN) with linespoints lw 1.5 " + colour +
                (contact == "course" ? " pt 7 ps 0.6 dt 1" : " pt 6 ps 0.8 dt 2") + " title " +
                gnuplot_quote(contact + " contacts");
    g.panels.push_back(p);
  }
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = g.title;
  f.caption = "Each panel: one solver's highest point of each flight (after impact k, up to impact k + 1), read off "
              "its state every step, over the exact law's (thick grey, h = " + format_number(law.height) +
              " m, e = " + format_number(law.restitution) +
              (law.drag > 0 ? ", linear drag k = " + format_number(law.drag) + " 1/s: u/k - (g/k^2) ln(1 + k u/g) after "
                              "an impact at speed u" : ": h e^{2k}") + "), on the same axes in every panel; log scale. Solid: "
              "the course's contacts (the state repaired after the step that crossed the floor); dashed: event "
              "contacts (the crossing located inside the step). An adaptive solver locates every crossing whatever "
              "the rule, so it runs once. Sampling every dt misses a top by at most g dt^2/8 = " +
              format_significant(law.gravity * dt * dt / 8, 2) + " m. Flights before T = " +
              b.use.horizon.text(*ball) + " and the largest relative apex error over impacts 1.." +
              std::to_string(scored_impacts) + ": " + apex_sentence(t) + ".";
  f.script = panel_grid_script(g);
  f.height = panel_grid_height(g);
  return f;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& s : phase_scenes())
    if (auto it = tables.find(s.name); it != tables.end()) all.push_back(phase_figure(s, it->second));
  for (const auto& c : chain_scenes())
    if (auto it = tables.find("snapshots-" + c.scene.table_name()); it != tables.end()) all.push_back(snapshots_figure(c, it->second));
  std::map<std::string, std::vector<PhaseErrorRun>> by_table;
  for (const auto& r : phase_error_runs()) by_table[r.table].push_back(r);
  for (const auto& [name, runs] : by_table)
    if (auto it = tables.find(name); it != tables.end()) all.push_back(phase_error_figure(runs, it->second));
  for (const auto& b : bounce_scenes())
    if (auto it = tables.find("trajectory-" + b.scene.table_name()); it != tables.end())
      all.push_back(apex_figure(b, it->second));
  return all;
}

}  // namespace

Experiment trajectories_experiment() {
  return {"trajectories", "Trajectories: what each solver's motion looks like",
          "One figure per scene, one panel per solver on the same axes, the exact solution or a tight reference in "
          "grey beneath: " +
              declared_text(declared_scenes(&SuiteUse::portrait), [](const auto& d) {
                const auto p = make_scene(d.scene);
                return "(" + d.use.a + ", " + d.use.b + "), dt = " + d.use.dt.text(*p) + ", " + d.use.full.text(*p) +
                       "; quick " + d.use.quick.text(*p);
              }) +
              "; the chains of " + declared_text(chain_scenes(), [](const auto& c) {
                return "dt = " + c.use.dt.text(*make_scene(c.scene)) + ", " + std::to_string(c.use.instants) + " instants";
              }) +
              "; the apex heights of " + declared_text(bounce_scenes(), [](const auto& b) {
                return "dt = " + format_number(b.use.dts.front()) + ", " + b.use.horizon.text(*make_scene(b.scene)) +
                       ", course and event contacts";
              }) +
              "; and the phase error against time of " + declared_text(declared_scenes(&SuiteUse::phase_error), [](const auto& d) {
                return std::to_string(d.use.periods_full) + " periods, quick " + std::to_string(d.use.periods_quick);
              }) + " for symplectic and non-symplectic methods of the same orders, with fitted log-log slopes.",
          cases, figures};
}

}  // namespace solverlab
