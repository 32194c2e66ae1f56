// trajectories — what each solver's motion looks like: one figure per scene, one small panel
// per solver with the same axes and scale in every panel, the exact solution (kepler,
// harmonic) or a tight reference (spring-pendulum: odeint-rkf78 at rtol = atol = 1e-13, the
// suite's truth, experiments/metrics/truth.h) in thick grey beneath.
//   trajectory-<problem> / phase-<problem>  every scene that declares a portrait
//                           (experiments/suite_use.h): the two coordinates it names, at its
//                           step, over its horizon (quick and full);
//   snapshots-<problem>     every scene that declares chain snapshots: the chain at a few
//                           instants;
//   trajectory-<problem>    every scene that declares bounces: the apex of each flight
//                           against the exact law h e^(2k), course and event contacts;
//   phase-error-<problem>   every scene that declares a phase-error study (kepler): the
//                           along-track (phase) error against time, log-log, for a symplectic
//                           and a non-symplectic explicit one-step method of each declared
//                           order (the first registered of each, experiments/case_helpers.h:
//                           first_explicit_one_step), 10^4 orbits (quick 10^3), with fitted
//                           slopes (experiments/metrics/phase_error.h: theory predicts 1 and 2).
// The panels are the solvers trajectory_panel_solvers() chooses from their properties
// (experiments/case_helpers.h).
// The step sizes are chosen so that the differences are visible in a panel: at 200 steps an
// orbit the explicit and implicit Euler orbits leave the ellipse within a few orbits while
// the symplectic ones precess about it. odeint-dopri5 is adaptive: rtol = atol = 1e-6, its
// state sampled every dt. A run stops at a blow-up (|s| above 1e12 (1 + |s0|), relative
// energy error above 1e6, a failed step): its curve ends at a black dot and the panel's
// title says when. This file runs the cases; trajectories_figures.cpp describes the figures.
#include <algorithm>
#include <cmath>

#include "experiments/bouncing_ball_helpers.h"
#include "experiments/metrics/phase_error.h"
#include "experiments/metrics/truth.h"
#include "experiments/trajectories.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

namespace {
constexpr double adaptive_tol = trajectory_adaptive_tol;
constexpr long max_rows_per_run = 1200;  // ~100 points an orbit: smooth, and quick to draw
// The exact curve's points a period at least: a polygon of N sides departs from its circle by
// 1 - cos(pi/N) of the radius, 7.5e-5 at 256, far below a line's width.
constexpr double exact_points_per_period = 256;
}  // namespace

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

namespace {
std::string spec_of(const std::string& solver) {
  return make_solver(solver)->is_adaptive()
             ? solver + ":rtol=" + format_number(adaptive_tol) + ",atol=" + format_number(adaptive_tol)
             : solver;
}
std::string reference_spec() {
  return truth_solver(TruthRole::reference) + ":rtol=" + format_number(truth_tolerance) +
         ",atol=" + format_number(truth_tolerance);
}
}  // namespace

std::string reference_words() {
  return truth_solver(TruthRole::reference) + " at rtol = atol = " + format_number(truth_tolerance);
}
std::string adaptive_words() {
  std::vector<std::string> adaptive;
  for (const auto& s : trajectory_panel_solvers())
    if (make_solver(s)->is_adaptive()) adaptive.push_back(s);
  return adaptive.empty() ? "" : "; " + join_words(adaptive) + " adaptive at rtol = atol = " + format_number(adaptive_tol);
}

namespace {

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
  else {  // the exact solution, evenly in time: as densely as the solvers' samples, or more
    const auto period = p->period();
    const long steps = std::lround(t_end / s.dt);
    const long samples = std::max(steps / every, period ? long(std::ceil(exact_points_per_period * t_end / period->value)) : 0L);
    for (long k = 0; k <= samples; ++k)
      tr.steps.push_back(0), tr.t.push_back(t_end * double(k) / double(samples)), tr.s.emplace_back();
  }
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

}  // namespace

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
std::vector<ChainScene> chain_scenes() { return declared_scenes(&SuiteUse::snapshots); }
std::vector<BounceScene> bounce_scenes() { return declared_scenes(&SuiteUse::bounces); }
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

namespace {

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

// Chain snapshots (a scene that declares them, experiments/suite_use.h): the chain (the anchor at
// the origin and the masses, the state's positions as (x, y) pairs) at a few instants, per
// solver, over the tight reference's chains in grey. A run that blows up stops its chains there.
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
const CsvRow apex_header = {"solver", "contact", "dt", "k", "apex", "apex_exact", "failure"};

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
          cases, trajectories_figures};
}

}  // namespace solverlab
