// energy — relative energy error e(t) = (E(t) - E0)/E_scale against time over long horizons,
// one curve per fixed-step solver (hand-written and library), and kepler's relative angular
// momentum error (L - L0)/|L0|. E, E_scale and L are the problem's own energy(),
// energy_scale() and invariant(). Each run records ~500 log-spaced points through the
// simulate() observer; each point carries the signed error at that step and its envelope
// (max |e| since the previous point), which is what the log-log figures draw. A run stops at
// a blow-up (|s| above 1e12 (1 + |s0|), relative energy error above 1e6, a failed step): its
// curve ends there and the table says why and when.
// The drift class of each run (GAIN / LOSS / BOUNDED / FAILED) is decided over every step by
// classify_drift() (experiments/metrics/energy_trace.h): bounded when the least-squares drift
// moves e over the run by no more than its oscillation amplitude about the fitted line and
// max |e| < 0.1, or when max |e| <= 1e-10 (round-off); else GAIN or LOSS by the sign of the
// slope (drift_rule() says it with the constants, in every caption). Geometric integration predicts BOUNDED for the symplectic
// methods (those whose SolverProperties declare it; Hairer, Lubich & Wanner, "Geometric
// Numerical Integration", IX.8) and a drift for the others.
// Scenes: every scene that declares a long run (experiments/suite_use.h): one step per scene,
// common to every solver, chosen in the scene's file so that omega_max dt sits well inside the
// imaginary-axis intervals of rk3 (sqrt 3), rk4 (2 sqrt 2) and the Verlets (2).
// Euler, midpoint and AB2 have no stability interval on the imaginary axis (Euler multiplies an
// undamped mode's energy by 1 + (w dt)^2 every step), so no dt keeps them bounded; whether
// they blow up before T at these dt is a result the table records. Measured (full size):
// euler on kepler does not blow up: it gains energy until the orbit is unbound (final error
// +1.09) and the moon escapes; implicit-euler loses it until the moon falls in and Newton
// fails at t = 4.4; euler and AB2 blow up on rope-chain, euler on spring-pendulum.
#include "experiments/metrics/energy_trace.h"

#include <algorithm>
#include <cmath>

#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "support/names.h"
#include "support/format.h"
#include "problems/registry.h"
#include "solvers/registry.h"

namespace solverlab {

namespace {

struct EnergyScene {
  Scene scene;
  double dt, t_full, t_quick;
  std::string dt_label;
};

// Every scene that declares a long run (experiments/suite_use.h), its step and horizons in time.
std::vector<EnergyScene> scenes() {
  std::vector<EnergyScene> all;
  for (const auto& d : declared_scenes(&SuiteUse::energy)) {
    const auto p = make_scene(d.scene);
    all.push_back({d.scene, d.use.dt.in_time(*p), d.use.full.in_time(*p), d.use.quick.in_time(*p), d.use.dt.text(*p)});
  }
  return all;
}

constexpr int samples_per_run = 300;

}  // namespace

// The methods that preserve a modified energy are those whose declared symplecticity holds
// for the scene's forces (SolverProperties, holds_for): figure grouping only.
std::string energy_group(const std::string& solver, ForceType forces) {
  if (solver_family(solver) != "hand-written") return "library";
  return holds_for(make_solver(solver)->properties(), forces).symplectic ? "symplectic" : "other";
}

namespace {

const CsvRow header = {"scene", "solver", "family", "group", "dt", "t_end", "step", "t",
                       "energy_error", "energy_envelope", "momentum_error", "momentum_envelope",
                       "last", "energy_class", "energy_drift_rate", "energy_secular_change",
                       "energy_oscillation", "energy_first_half_max",
                       "energy_second_half_max", "momentum_class", "momentum_drift_rate",
                       "momentum_secular_change", "momentum_oscillation",
                       "momentum_first_half_max", "momentum_second_half_max", "failure",
                       "failure_time", "f_evals"};

std::vector<CsvRow> rows_of(const EnergyScene& s, const std::string& solver, double t_end,
                            const EnergyTrace& tr) {
  std::vector<CsvRow> rows;
  const CsvRow none(15, "");
  for (size_t i = 0; i < tr.samples.size(); ++i) {
    const EnergySample& p = tr.samples[i];
    CsvRow row = {s.scene.label(), solver, solver_family(solver), energy_group(solver, force_type(*make_scene(s.scene))),
                  csv_number(s.dt),
                  csv_number(t_end), std::to_string(p.step), csv_number(p.t), csv_number(p.energy_error),
                  csv_number(p.energy_envelope), csv_number(p.momentum_error),
                  csv_number(p.momentum_envelope)};
    const bool last = i + 1 == tr.samples.size();
    row.push_back(last ? "1" : "0");
    if (!last) {
      row.insert(row.end(), none.begin(), none.end());
    } else {
      for (const auto* trend : {&tr.energy, &tr.momentum}) {
        const bool present = trend == &tr.energy || tr.has_momentum;
        row.push_back(present ? drift_name(classify_drift(*trend, tr.run.failed)) : missing_value);
        row.push_back(present ? csv_number(trend->slope()) : missing_value);
        row.push_back(present ? csv_number(trend->secular_change()) : missing_value);
        row.push_back(present ? csv_number(trend->oscillation()) : missing_value);
        row.push_back(present ? csv_number(trend->first_half_max) : missing_value);
        const bool reached_second_half = !tr.run.failed || tr.run.failure_time > t_end / 2;
        row.push_back(present && reached_second_half ? csv_number(trend->second_half_max) : missing_value);
      }
      row.push_back(tr.run.failure);
      row.push_back(tr.run.failed ? csv_number(tr.run.failure_time) : missing_value);
      row.push_back(std::to_string(tr.run.f_evals));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<Case> cases(const SuiteConfig& config) {
  return cases_per_scene_and_solver("energy", scenes(), header,
                                    [quick = config.quick](const auto& s, const std::string& solver) {
    auto problem = make_problem(s.scene.problem, s.scene.settings);
    const double t_end = quick ? s.t_quick : s.t_full;
    return rows_of(s, solver, t_end, trace_energy(*problem, solver, s.dt, t_end, samples_per_run));
  });
}

// The unit of the time axis from the scene, with its period where it has one ("time units;
// one period = 6.28").
std::string time_axis_unit(const Scene& scene) {
  const auto problem = make_problem(scene.problem, scene.settings);
  const auto period = problem->period();
  const std::string unit = problem->time_unit();
  return unit + (period ? "; one period = " + format_significant(period->value, 3) + (unit == "s" ? " s" : "") : std::string());
}

// The last row of each solver: the run's summary (records of `table`: they live as long).
std::vector<CsvRecord> last_rows(const CsvTable& table) {
  std::vector<CsvRecord> rows;
  for (const auto& r : table.records())
    if (r.text("last") == "1") rows.push_back(r);
  return rows;
}

const EnergyScene& scene_of(const std::string& table) {
  static const auto all = scenes();
  for (const auto& s : all)
    if ("energy-" + s.scene.table_name() == table) return s;
  return all.front();
}

// The energy (or momentum) error of the runs of `group` ("other", "symplectic", "library": the
// group column; "hand-written": the family, drawn as two panels, its "other" and "symplectic"
// groups, at most 8 curves each).
Figure figure_for(const std::string& name, const CsvTable& table, const std::string& group, bool momentum) {
  const std::string selector = group == "hand-written" ? "family" : "group";
  CsvTable part = table;
  std::erase_if(part.rows, [&](const CsvRow& r) { return part.record(r).text(selector) != group; });
  const EnergyScene& s = scene_of(name);
  const std::string who = group == "other"        ? "non-symplectic hand-written solvers"
                          : group == "symplectic" ? "symplectic hand-written solvers"
                          : group == "library"    ? "Boost.Odeint and GSL fixed-step references"
                                                  : "hand-written solvers";
  const std::string y = momentum ? "momentum_envelope" : "energy_envelope";
  Figure f;
  f.name = name + (momentum ? "-momentum-" : "-") + group;
  f.table = name;
  f.title = std::string(momentum ? "Angular momentum" : "Energy") + " error, " + s.scene.label() +
            ", dt = " + s.dt_label + ": " + who;
  f.caption = (momentum ? "|L - L0|/|L0|" : std::string("|E - E0|/E_scale")) +
              " against time, log-log; each point is the largest error since the previous one, so a "
              "bounded oscillation shows as a flat band and a drift as a rising line (slope 1: linear "
              "growth). The legend gives each run's class over the horizon: " + drift_rule() + "." +
              coincidence_sentence(curves_of(part, "solver", "t", y));
  std::vector<std::string> stopped;
  for (const auto& r : last_rows(part))
    if (!r.text("failure").empty()) stopped.push_back(r.text("solver"));
  if (!stopped.empty()) f.caption += " A black ring marks where a run stopped early: " + join_words(stopped) + ".";
  const std::vector<std::string> groups =
      group == "hand-written" ? std::vector<std::string>{"other", "symplectic"} : std::vector<std::string>{group};
  for (const auto& g : groups) {
    std::vector<CsvRecord> runs;
    for (const auto& r : last_rows(part))
      if (r.text("group") == g) runs.push_back(r);
    // At most 8 curves a panel: a larger group in equal parts.
    const size_t parts = (runs.size() + 7) / 8;
    for (size_t k = 0; k < parts; ++k) {
    Panel p;
    if (groups.size() > 1) p.title = g == "symplectic" ? "symplectic" : "not symplectic";
    if (parts > 1) p.title += (p.title.empty() ? "" : " ") + std::string("(") + std::to_string(k + 1) + " of " + std::to_string(parts) + ")";
    p.x = {.label = "t (" + time_axis_unit(s.scene) + ")", .scale = Scale::log};
    // A floor: runs from rest (the rope) start many decades below where anything happens.
    p.y = {.label = momentum ? "|L - L0| / |L0|" : "|E - E0| / E_scale", .scale = Scale::log,
           .min = momentum ? 1e-17 : 1e-12};
    bool any_stopped = false;
    for (size_t i = k * runs.size() / parts; i < (k + 1) * runs.size() / parts; ++i) {
      const CsvRecord& r = runs[i];
      p.series.push_back({.title = r.text("solver") + ": " + r.text(momentum ? "momentum_class" : "energy_class"),
                          .mark = Mark::line_and_points, .look = solver_look(r.text("solver")),
                          .where = {{"solver", r.text("solver")}}, .x = "t", .y = y, .marker_every = 30});
      any_stopped = any_stopped || !r.text("failure").empty();
    }
    if (p.series.empty()) continue;
    if (any_stopped)
      for (size_t i = k * runs.size() / parts; i < (k + 1) * runs.size() / parts; ++i)
        p.series.push_back({.title = "run stopped early", .mark = Mark::points, .look = highlight_look(),
                            .where = {{"failure", "", true}, {"solver", runs[i].text("solver")}}, .x = "t", .y = y});
    f.panels.push_back(std::move(p));
    }
  }
  f.columns = int(f.panels.size());
  if (f.panels.size() > 1) f.width = 1500;
  if (f.panels.empty()) f.panels.push_back({});  // no run of the group: an empty panel, still described
  return f;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& [name, table] : tables) {
    const CsvTable& t = table;  // a name the lambda below can capture (clang 14: not a binding)
    for (const std::string group : {"other", "symplectic", "library"})
      // A group with no solver on this scene (no symplectic one where forces depend on
      // velocity: holds_for) has no figure.
      if (std::any_of(t.rows.begin(), t.rows.end(), [&](const CsvRow& r) { return t.record(r).text("group") == group; }))
        all.push_back(figure_for(name, table, group, false));
    if (table.rows.empty() || table.row(0).text("momentum_error") == missing_value) continue;
    for (const std::string group : {"hand-written", "library"}) all.push_back(figure_for(name, table, group, true));
  }
  return all;
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  std::vector<ReportTable> all;
  for (const auto& [name, table] : tables) {
    const auto last = last_rows(table);
    if (last.empty()) continue;
    for (const std::string quantity : {"energy", "momentum"}) {
      if (last[0].text(quantity + "_class") == missing_value) continue;
      const bool momentum = quantity == "momentum";
      ReportTable t;
      t.title = std::string(momentum ? "Angular momentum" : "Energy") + " drift on " + last[0].text("scene") +
                " (dt = " + scene_of(name).dt_label + ", T = " + csv_significant(last[0].text("t_end"), 3) + ")";
      t.caption = std::string("Per solver: the drift class, the signed relative error at the end (") +
                  (momentum ? "(L - L0)/|L0|" : "(E - E0)/E_scale") +
                  "; positive: gained), the least-squares drift rate of the signed error over every step, "
                  "the change b T that drift makes over the run and the oscillation amplitude about it. " +
                  drift_rule() + ". A run that stopped early is FAILED, with the time and reason.";
      t.header = {"solver", "class", "final signed error", "drift rate (1/time)", "drift over the run b T",
                  "oscillation amplitude", "stopped"};
      for (const auto& r : last) {
        const std::string stopped =
            r.text("failure").empty() ? "" : "t = " + csv_significant(r.text("failure_time"), 3) + ": " + r.text("failure");
        t.rows.push_back({r.text("solver"), r.text(quantity + "_class"), csv_significant(r.text(quantity + "_error"), 3),
                          csv_significant(r.text(quantity + "_drift_rate"), 3),
                          csv_significant(r.text(quantity + "_secular_change"), 3),
                          csv_significant(r.text(quantity + "_oscillation"), 3), stopped});
      }
      all.push_back(std::move(t));
    }
  }
  return all;
}

}  // namespace

Experiment energy_experiment() {
  Experiment e{"energy", "Energy: drift over long horizons",
               "Relative energy error (E - E0)/E_scale against time for every fixed-step solver, one "
               "common dt per scene (" +
                   declared_text(declared_scenes(&SuiteUse::energy), [](const auto& d) {
                     const auto p = make_scene(d.scene);
                     return "dt = " + d.use.dt.text(*p) + " over " + d.use.full.text(*p) + "; quick " + d.use.quick.text(*p);
                   }) +
                   "), and the error of each further invariant the scene declares (an orbit's angular momentum). Each run is classed GAIN, LOSS or BOUNDED (" + drift_rule() +
               "), or FAILED when it blew up.",
               cases, figures};
  e.report_tables = report_tables;
  return e;
}

}  // namespace solverlab
