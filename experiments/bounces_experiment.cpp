// bounces — how each solver's bounces follow the exact law, on every scene that declares
// bounces (experiments/suite_use.h, BounceStudy; the bouncing ball: linear air drag k, vx0 = 0,
// height 1 m, e = 0.8, rest_speed 0.05 m/s; experiments/bouncing_ball_helpers.h): impact
// times t_k, the roots of the closed-form flight under drag (problems/ball_flight.h), and the
// vertical energy after impact k, E_k/(g h) = u_k^2/(2 g h). Drag matters: without it every
// method of order >= 2 is exact on the parabolas and their tables are identical.
// Per hand-written fixed-step solver, at the declared steps (dt = 1e-2 and 1e-3) to the horizon, with
// contact=course (the course's doConstraints repairs s2 after the step: the impact is
// recorded at the step's end, so t_k is late by up to dt) against contact=event (the loop
// bisects the step for the crossing). The adaptive references always locate the crossing
// (solvers/references/stepped_adaptive.cpp, whatever `contact` says): run once, at
// rtol = atol = 1e-10. Metrics over every impact of the law (up to its resting one): max
// |t_k - t_k exact| (s) and max relative error of E_k; the impacts made (a run that rested
// early or bounced on past the law's rest is incomplete); f-evaluations, and for multistep
// solvers the restarts (one after each contact, each paying its starting step).
// Trajectories y(t) at dt = 1e-2 (course contacts) show what position-verlet does at a
// bounce (it keeps its previous position, so the reversed velocity is ignored: the course,
// "State-Space Verlet? (5)": "simple 'bouncy balls' walls still won't work") and that ab2,
// which restarts its history after each bounce, bounces like a one-step method.
#include <algorithm>
#include <cmath>

#include "experiments/bouncing_ball_helpers.h"
#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/lab_link.h"
#include "problems/registry.h"
#include "support/names.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

constexpr double reference_tol = 1e-10;

// The scenes that declare bounces (experiments/suite_use.h, BounceStudy: the ball dropped from
// rest with no drag), each with its tables' and figures' stem ("bouncing-ball").
using BounceScene = Declared<BounceStudy>;
std::vector<BounceScene> bounce_scenes() { return declared_scenes(&SuiteUse::bounces); }
std::string stem(const BounceScene& b) { return b.scene.table_name(); }
// The course's headline one- and two-step methods (SolverProperties::showcase <= 2): what
// position-verlet and ab2 do at a bounce beside the one-step ones.
std::vector<std::string> trajectory_solvers() { return showcase_solvers(2); }

const CsvRow bounce_header = {"solver", "family", "contact", "dt", "tol", "k", "t", "t_exact",
                              "t_error", "energy_ratio", "energy_ratio_exact", "energy_rel_error",
                              "rested", "failure", "f_evals", "impacts_exact", "restarts"};
const CsvRow trajectory_header = {"solver", "t", "y", "y_exact"};

std::unique_ptr<Problem> ball_with(const BounceScene& b, const std::string& contact) {
  std::vector<std::string> s = b.scene.settings;
  s.insert(s.end(), b.use.settings.begin(), b.use.settings.end());
  s.push_back("contact=" + contact);
  return make_problem(b.scene.problem, s);
}

// One run's impacts as rows; a run with none is one row with k = 0 (a point, not a gap).
std::vector<CsvRow> bounce_rows(const BounceScene& b, const std::string& solver, const std::string& contact,
                                std::optional<double> dt, std::optional<double> tol) {
  auto ball = ball_with(b, contact);
  auto s = make_solver(tol ? solver + ":rtol=" + format_number(*tol) + ",atol=" + format_number(*tol) : solver);
  RunOptions options;
  options.dt = dt.value_or(0);
  options.t_end = b.use.horizon.in_time(*ball);
  const RunResult run = simulate(*ball, *s, options);
  const BallLaw law = ball_law(*ball);
  const CsvRow head = {solver, solver_family(solver), contact, dt ? csv_number(*dt) : missing_value,
                       tol ? csv_number(*tol) : missing_value};
  // A multistep solver starts afresh after every contact that changed the state.
  const bool multistep = !s->is_adaptive() && find_solver(solver).properties.steps > 1;
  const CsvRow tail = {std::to_string(run.f_evals), std::to_string(law.impacts_until_rest()),
                       std::to_string(multistep ? run.contacts.size() : 0)};
  std::vector<CsvRow> rows;
  for (const Bounce& b : floor_bounces(law, run)) {
    CsvRow row = head;
    row.insert(row.end(), {std::to_string(b.k), csv_number(b.t), csv_number(b.t_exact),
                           csv_number(std::abs(b.t - b.t_exact)), csv_number(b.energy_ratio),
                           csv_number(b.energy_ratio_exact),
                           csv_number(std::abs(b.energy_ratio - b.energy_ratio_exact) / b.energy_ratio_exact),
                           b.rested ? "1" : "0", run.failure});
    row.insert(row.end(), tail.begin(), tail.end());
    rows.push_back(std::move(row));
  }
  if (rows.empty()) {
    CsvRow row = head;
    row.insert(row.end(), {"0", missing_value, missing_value, missing_value, missing_value,
                           missing_value, missing_value, "0", run.failure});
    row.insert(row.end(), tail.begin(), tail.end());
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<Case> cases(const SuiteConfig&) {
  std::vector<Case> all;
  for (const auto& b : bounce_scenes()) {
    const auto ball = ball_with(b, "course");
    const std::string bounces = stem(b) + "-bounces", trajectory = stem(b) + "-trajectory";
    for (const auto& solver : solvers_for(*ball, SolverKind::fixed_step)) {
      if (solver_family(solver) != "hand-written") continue;
      for (const std::string contact : {"course", "event"})
        for (double dt : b.use.dts)
          all.push_back({stem(b) + "/" + solver + "/" + contact + "/dt=" + format_number(dt), bounces, bounce_header,
                         [b, solver, contact, dt] { return bounce_rows(b, solver, contact, dt, std::nullopt); }});
    }
    for (const auto& solver : solvers_for(*ball, SolverKind::adaptive))
      all.push_back({stem(b) + "/" + solver, bounces, bounce_header,
                     [b, solver] { return bounce_rows(b, solver, "event", std::nullopt, reference_tol); }});
    for (const auto& solver : trajectory_solvers())
      all.push_back({trajectory + "/" + solver, trajectory, trajectory_header, [b, solver] {
                       auto ball = ball_with(b, "course");
                       auto s = make_solver(solver);
                       std::vector<CsvRow> rows;
                       State exact;
                       const RunOptions options{b.use.dts.front(), b.use.trajectory.in_time(*ball)};
                       simulate(*ball, *s, options, [&](long, double t, const State& x) {
                         ball->exact(t, exact);
                         rows.push_back({solver, csv_number(t), csv_number(x[1]), csv_number(exact[1])});
                       });
                       return rows;
                     }});
  }
  return all;
}

// The energy figures: every headline method (showcase <= 3, the symplectic ones with them);
// the impact-time figure, two curves each: the three headline ones (showcase 1).
std::vector<std::string> figure_solvers() { return showcase_solvers(3); }
std::vector<std::string> time_error_solvers() { return showcase_solvers(1); }
// The chosen solvers that ran: a figure drawn from tables that a shard, an older run or a
// solver registered since (the choice reads the registry) did not fill draws only what is there.
std::vector<std::string> present_in(std::vector<std::string> solvers, const CsvTable& table) {
  const auto ran = distinct(table, "solver");
  std::erase_if(solvers, [&](const std::string& s) { return std::find(ran.begin(), ran.end(), s) == ran.end(); });
  return solvers;
}
constexpr int kDrawnImpacts = 21;  // the impact figures' x range: k = 1..21

// The curves of the bounce table for `solvers` at one contact mode and dt, named by solver.
std::vector<Curve> bounce_curves(const CsvTable& t, const std::vector<std::string>& solvers,
                                 const std::string& contact, double dt, const std::string& y) {
  std::vector<Curve> curves;
  for (const auto& solver : solvers) {
    Curve c{solver, {}};
    for (const auto& r : t.records())
      if (r.text("solver") == solver && r.text("contact") == contact && r.text("dt") != missing_value &&
          std::abs(r.number("dt") - dt) < 1e-12 && r.text("k") != "0" && r.number("k") <= kDrawnImpacts &&
          r.text(y) != missing_value)
        c.points.emplace_back(r.number("k"), r.number(y));
    curves.push_back(std::move(c));
  }
  return curves;
}

// The exact law's E_k as the figure draws it (thick grey, from the first run's rows), first among
// `curves`, so that a solver drawn on top of the law is named with it; points as the log axis
// draws them.
std::vector<Curve> with_exact_law(const CsvTable& t, std::vector<Curve> curves) {
  if (t.rows.empty()) return curves;
  const CsvRecord first = t.row(0);
  Curve law{"exact E_k", {}};
  for (const auto& r : t.records())
    if (r.text("solver") == first.text("solver") && r.text("contact") == first.text("contact") &&
        r.text("dt") == first.text("dt") && r.text("k") != "0" && r.number("k") <= kDrawnImpacts &&
        r.text("energy_ratio_exact") != missing_value)
      law.points.emplace_back(r.number("k"), r.number("energy_ratio_exact"));
  curves.insert(curves.begin(), std::move(law));
  // The axis is logarithmic: E_k = 0 (the resting impact) is not drawn, so it is not compared.
  for (auto& c : curves) std::erase_if(c.points, [](const auto& p) { return !(p.second > 0); });
  return curves;
}

// Per solver, from the figure's rows: impacts before the horizon, the largest relative
// departure of E_k from the law e^{2k} and its sign, and which runs came to rest.
std::string impact_sentence(const CsvTable& t, const std::vector<std::string>& solvers,
                            const std::string& contact, double dt, const std::string& horizon) {
  std::string text;
  std::vector<std::string> rested;
  for (const auto& solver : solvers) {
    int impacts = 0;
    double worst = 0;
    for (const auto& r : t.records()) {
      if (r.text("solver") != solver || r.text("contact") != contact || r.text("dt") == missing_value ||
          std::abs(r.number("dt") - dt) > 1e-12 || r.text("k") == "0")
        continue;
      ++impacts;
      if (r.number("k") > kDrawnImpacts || r.text("energy_ratio_exact") == missing_value) continue;  // not drawn
      const double e = r.number("energy_ratio") / r.number("energy_ratio_exact") - 1;
      if (std::abs(e) > std::abs(worst)) worst = e;
      if (r.text("rested") == "1" && std::find(rested.begin(), rested.end(), solver) == rested.end())
        rested.push_back(solver);
    }
    text += (text.empty() ? "" : "; ") + solver + " " + std::to_string(impacts) + " impacts, " +
            (std::abs(worst) <= 0.01 ? "within 1 % of the law" : format_significant(100 * worst, 2) + " %");
  }
  return " Per solver, impacts before T = " + horizon + " and E_k's largest departure from "
         "the law over the drawn k <= " + std::to_string(kDrawnImpacts) + " (+ gained, - lost): " + text + ". " +
         (rested.empty() ? std::string("No run came to rest: every curve ends at the horizon.")
                         : "Came to rest before the horizon: " + join_words(rested) + ".");
}

// Per solver, the highest point after the first exact impact (the first minimum of y_exact)
// beside the exact one: how high each rebounds, from the trajectory table.
std::string rebound_sentence(const CsvTable& t) {
  double first_impact = INFINITY, exact_apex = 0;
  std::string text;
  for (const auto& solver : distinct(t, "solver")) {
    std::vector<CsvRecord> rows;
    for (const auto& r : t.records())
      if (r.text("solver") == solver) rows.push_back(r);
    for (size_t i = 1; i + 1 < rows.size() && !std::isfinite(first_impact); ++i)
      if (rows[i].number("y_exact") <= rows[i - 1].number("y_exact") && rows[i].number("y_exact") < rows[i + 1].number("y_exact"))
        first_impact = rows[i].number("t");
    double apex = -INFINITY;
    for (const auto& r : rows)
      if (r.number("t") > first_impact) {
        apex = std::max(apex, r.number("y"));
        exact_apex = std::max(exact_apex, r.number("y_exact"));
      }
    if (std::isfinite(apex)) text += (text.empty() ? "" : "; ") + solver + " " + format_significant(apex, 2) + " m";
  }
  if (text.empty()) return "";
  return " Highest point after the first impact (exact " + format_significant(exact_apex, 2) + " m): " + text + ".";
}

// The impact-time error figure's curves, named as its legend names them ("rk4, event").
std::vector<Curve> time_error_curves(const CsvTable& t, double dt) {
  std::vector<Curve> all;
  for (const std::string contact : {"course", "event"})
    for (auto& c : bounce_curves(t, time_error_solvers(), contact, dt, "t_error")) {
      c.name += ", " + contact;
      all.push_back(std::move(c));
    }
  return all;
}

// A bounce table's rows of one run: solver, contact and (for a fixed-step one) dt.
std::vector<RowFilter> run_of(const std::string& solver, const std::string& contact, std::optional<double> dt) {
  std::vector<RowFilter> where = {{"solver", solver}, {"contact", contact}};
  if (dt) where.push_back({"dt", csv_number(*dt)});
  return where;
}

// The exact law, from the first run's rows (every run carries it), thick grey beneath.
Series law_series(const CsvTable& t, const std::string& title, const std::string& x, const std::string& y) {
  Look grey = reference_look();
  grey.width = 5;
  grey.dash = 1;
  if (t.rows.empty()) return {.title = title, .look = grey};
  const CsvRecord first = t.row(0);
  std::vector<RowFilter> where = {{"solver", first.text("solver")}};
  if (std::find(t.header.begin(), t.header.end(), "contact") != t.header.end()) where.push_back({"contact", first.text("contact")}), where.push_back({"dt", first.text("dt")});
  return {.title = title, .look = grey, .where = where, .x = x, .y = y};
}

// The impact-time error of one run as drawn on the log axis: an error of exactly 0 at 1e-17.
Series time_error_series(const CsvTable& t, const std::string& solver, const std::string& contact,
                         std::optional<double> dt, const std::string& title, Look look) {
  Series s{.title = title, .mark = Mark::line_and_points, .look = look};
  for (const auto& r : t.records())
    if (r.text("solver") == solver && r.text("contact") == contact && r.text("k") != "0" &&
        (!dt || r.text("dt") == csv_number(*dt)) && r.text("t_error") != missing_value)
      s.points.push_back({r.number("k"), std::max(r.number("t_error"), 1e-17)});
  return s;
}

Figure titled(const std::string& name, const std::string& title, const std::string& caption, const std::string& table) {
  Figure f;
  f.name = name, f.title = title, f.caption = caption, f.table = table;
  return f;
}

Panel impacts_panel(const std::string& y_label) {
  return {.x = {.label = "impact k", .min = 0.5, .max = kDrawnImpacts + 0.5, .tic_step = 2},
          .y = {.label = y_label, .scale = Scale::log}};
}

// One scene's figures: the energy after each impact at the coarse step, the impact times at the
// fine one (coarse and fine: the study's first and last dt).
std::vector<Figure> figures_of(const BounceScene& b, const Tables& tables) {
  std::vector<Figure> all;
  const std::string table = stem(b) + "-bounces";
  if (!tables.count(table)) return all;
  const CsvTable& bounces = tables.at(table);
  const auto ball = ball_with(b, "course");
  const BallLaw law = ball_law(*ball);
  const double coarse = b.use.dts.front(), fine = b.use.dts.back();
  const std::string horizon = b.use.horizon.text(*ball),
                    law_text = "e = " + format_significant(law.restitution, 3) + ", h = " + format_significant(law.height, 3) +
                               " m" + (law.drag > 0 ? ", linear drag k = " + format_significant(law.drag, 3) + " 1/s" : "");
  auto lab = [&](const std::string& contact, const std::vector<std::string>& solvers, double dt, double t_end) {
    std::vector<std::string> settings = b.scene.settings;
    settings.insert(settings.end(), b.use.settings.begin(), b.use.settings.end());
    settings.push_back("contact=" + contact);
    return lab_link(b.scene.problem, settings, solvers, dt, t_end);
  };
  const std::vector<std::string> shown = present_in(figure_solvers(), bounces);
  for (const std::string contact : {"course", "event"}) {
    Panel p = impacts_panel("E_k / (g h)");
    p.series.push_back(law_series(bounces, "exact E_k", "k", "energy_ratio_exact"));
    for (const auto& s : shown)
      p.series.push_back({.title = s, .mark = Mark::line_and_points, .look = solver_look(s),
                          .where = run_of(s, contact, coarse), .x = "k", .y = "energy_ratio"});
    Figure f = titled(stem(b) + "-energy-" + contact, "Vertical energy after each impact, contact=" + contact + ", dt = " + format_significant(coarse, 3),
"E_k/(g h) after impact k against the exact law's (thick grey), " + law_text + ". " +
                        std::string(contact == "course"
                                        ? "The course's repair after the step reflects the overshoot."
                                        : "The crossing is located inside the step, so E_k is set by the "
                                          "solver's error in flight alone.") +
                        impact_sentence(bounces, shown, contact, coarse, horizon) +
                        coincidence_sentence(with_exact_law(bounces, bounce_curves(bounces, shown, contact,
                                                                                   coarse, "energy_ratio"))),
table);
    if (p.series.size() > 9)  // the law and more than 8 solvers: registered solvers past the course's
      p.crowded_because = "every headline method of the course and its kind, compared impact by impact";
    f.panels = {std::move(p)};
    f.lab = lab(contact, shown, coarse, b.use.horizon.in_time(*ball));
    all.push_back(std::move(f));
  }
  {
    Panel p = impacts_panel("|t_k - t_k exact| (s)");
    const auto solvers = present_in(time_error_solvers(), bounces);
    // The same solver's event-contact run: dash-dotted, open points, a different open shape for
    // each solver (two solvers whose colours repeat still differ in their event curves).
    constexpr int open_points[] = {6, 8, 10, 12, 14, 4};
    for (size_t i = 0; i < solvers.size(); ++i)
      for (const std::string contact : {"course", "event"}) {
        Look look = solver_look(solvers[i]);
        if (contact == "event") look.dash = 4, look.point = open_points[i % std::size(open_points)];
        p.series.push_back(time_error_series(bounces, solvers[i], contact, fine, solvers[i] + ", " + contact, look));
      }
    if (p.series.size() > 8) p.crowded_because = "each headline method twice: contact=course and contact=event";
    Figure f = titled(stem(b) + "-time-error", "Impact-time error |t_k - t_k exact|, dt = " + format_significant(fine, 3),
"Each solver's own line: contact=course (the impact is recorded at the end of the "
                        "step that crossed the floor, up to dt late); the same colour dash-dotted with open points: "
                        "contact=event (bisected crossing). Errors of exactly 0 are drawn at 1e-17." +
                        range_sentence(time_error_curves(bounces, fine), true) +
                        coincidence_sentence(time_error_curves(bounces, fine)),
table);
    f.panels = {std::move(p)};
    f.lab = lab("course", present_in(time_error_solvers(), bounces), fine, b.use.horizon.in_time(*ball));
    all.push_back(std::move(f));
  }
  {
    // One panel per library: a reader tells about 8 curves apart in one panel.
    std::vector<Panel> panels;
    for (const auto& s : distinct(bounces, "solver")) {
      if (!make_solver(s)->is_adaptive()) continue;
      const std::string family = solver_family(s);
      auto same = std::find_if(panels.begin(), panels.end(), [&](const Panel& p) { return p.title == family; });
      if (same == panels.end()) {
        panels.push_back(impacts_panel("|t_k - t_k exact| (s)"));
        panels.back().title = family;
        panels.back().key = KeyPlace::below;
        same = panels.end() - 1;
      }
      same->series.push_back(time_error_series(bounces, s, "event", std::nullopt, s, solver_look(s)));
    }
    Figure f = titled(stem(b) + "-time-error-references", "Impact-time error of the adaptive references, rtol = atol = " + format_significant(reference_tol, 3),
"Every reference locates each crossing by bisection on its dense output or by "
                        "re-integration, then restarts; their impact times follow t_k to about the tolerance. "
                        "Errors of exactly 0 are drawn at 1e-17.",
table);
    f.columns = std::max<int>(1, int(panels.size()));
    f.panels = std::move(panels);
    f.height = 560;
    all.push_back(std::move(f));
  }
  if (auto it = tables.find(stem(b) + "-trajectory"); it != tables.end()) {
    const CsvTable& t = it->second;
    Panel p{.x = {.label = "time t (s)"},
            .y = {.label = "height y (m)", .min = -0.05 * law.height, .max = 1.05 * law.height}};
    p.series.push_back(law_series(t, "exact", "t", "y_exact"));
    for (const auto& s : distinct(t, "solver"))
      p.series.push_back({.title = s, .look = solver_look(s), .where = {{"solver", s}}, .x = "t", .y = "y"});
    if (p.series.size() > 9)  // the exact parabolas and more than 8 solvers
      p.crowded_because = "every headline method and its kind over the same flights, against one exact law";
    Figure f = titled(t.name, "Height y(t) over the first impacts, dt = " + format_significant(coarse, 3) + ", contact=course",
"Each solver's height against the exact parabolas (thick grey)." + rebound_sentence(t) +
                        coincidence_sentence(curves_of(t, "solver", "t", "y")),
t.name);
    f.panels = {std::move(p)};
    f.lab = lab("course", distinct(t, "solver"), coarse, b.use.trajectory.in_time(*ball));
    all.push_back(std::move(f));
  }
  return all;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& b : bounce_scenes())
    for (auto& f : figures_of(b, tables)) all.push_back(std::move(f));
  return all;
}

std::optional<ReportTable> report_table(const BounceScene& b, const Tables& tables) {
  const auto found = tables.find(stem(b) + "-bounces");
  if (found == tables.end()) return std::nullopt;
  const CsvTable& table = found->second;
  auto ball = ball_with(b, "course");
  const int exact_rest = ball_law(*ball).impacts_until_rest();
  const std::string every = "every impact (" + std::to_string(exact_rest) + ")";
  // Rebuild each run's bounces from its rows, then the same summary the tests check.
  auto summary = [&](const std::string& solver, const std::string& contact, const std::string& dt) {
    std::vector<Bounce> bounces;
    std::string failure, f_evals = "-";
    for (const auto& r : table.records()) {
      if (r.text("solver") != solver || r.text("contact") != contact || r.text("dt") != dt) continue;
      failure = r.text("failure"), f_evals = r.text("f_evals");
      if (r.text("k") == "0") continue;
      // Past the law's rest (a run bouncing on) the law has no impact: NA.
      auto value = [&](const char* column) { return r.text(column) == missing_value ? NAN : r.number(column); };
      bounces.push_back({int(r.number("k")), value("t"), value("t_exact"), value("energy_ratio"),
                         value("energy_ratio_exact"), r.text("rested") == "1"});
    }
    const BounceErrors e = bounce_errors(bounces, exact_rest);
    const std::string made = std::to_string(e.impacts) + (e.rest_impact ? ", rest" : ", not at rest");
    return CsvRow{e.time_error ? format_significant(*e.time_error, 3) : "no impact",
                  e.energy_error ? format_significant(*e.energy_error, 3) : "no impact",
                  failure.empty() ? made : made + ", " + failure, f_evals};
  };
  Scene study = b.scene;
  study.settings.insert(study.settings.end(), b.use.settings.begin(), b.use.settings.end());
  ReportTable t{study.label() + ": impacts against the exact law",
                "Over " + every + " of the exact law, up to the one that rests the ball: max |t_k - t_k exact| (s) and "
                "max relative error of E_k/(g h); impacts made (a run with another count, resting early or "
                "bouncing on, has an impact with no partner in the law and meets no impact-time target); "
                "f-evaluations of the whole run to T = " + b.use.horizon.text(*ball) + ", contact location "
                "included; restarts: the contacts after which a multistep solver starts afresh, each paying its "
                "starting step. Course contacts repair the state after the step (the impact is up to dt late); "
                "event contacts bisect for the crossing. The references always locate it.",
                {"solver", "dt", "course: max t_k error (s), " + every, "course: max E_k error", "course: impacts",
                 "course: f-evals", "event: max t_k error (s), " + every, "event: max E_k error", "event: impacts",
                 "event: f-evals", "restarts (event)"},
                {}};
  for (const auto& solver : distinct(table, "solver")) {
    const bool adaptive = make_solver(solver)->is_adaptive();
    for (double dt : b.use.dts) {
      const std::string d = adaptive ? missing_value : csv_number(dt);
      CsvRow row = {solver, adaptive ? "tol " + format_number(reference_tol) : d};
      const CsvRow course = adaptive ? CsvRow{"(located)", "", "", ""} : summary(solver, "course", d);
      const CsvRow event = summary(solver, "event", d);
      row.insert(row.end(), course.begin(), course.end());
      row.insert(row.end(), event.begin(), event.end());
      std::string restarts = "0";
      for (const auto& r : table.records())
        if (r.text("solver") == solver && r.text("contact") == "event" && r.text("dt") == d) restarts = r.text("restarts");
      row.push_back(restarts);
      t.rows.push_back(row);
      if (adaptive) break;
    }
  }
  return t;
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  std::vector<ReportTable> all;
  for (const auto& b : bounce_scenes())
    if (auto t = report_table(b, tables)) all.push_back(std::move(*t));
  return all;
}

}  // namespace

Experiment bounces_experiment() {
  std::string scenes;
  for (const auto& b : bounce_scenes()) {
    const auto ball = ball_with(b, "course");
    const BallLaw law = ball_law(*ball);
    std::vector<std::string> steps;
    for (double dt : b.use.dts) steps.push_back(format_number(dt));
    Scene study = b.scene;
    study.settings.insert(study.settings.end(), b.use.settings.begin(), b.use.settings.end());
    scenes += (scenes.empty() ? "" : "; ") + study.label() + " (dropped from " +
              format_number(law.height) + " m, e = " + format_number(law.restitution) + "), dt = " +
              join_words(steps) + ", T = " + b.use.horizon.text(*ball);
  }
  return {"bounces", "Bounces: impacts against the exact law",
          "A ball dropped from rest under gravity and linear air drag: impact times against the exact law's (the "
          "roots of the closed-form flight) over every impact, and vertical energy after each impact, per "
          "hand-written solver with the course's after-the-step repair "
          "(contact=course) and with the crossing located in the step (contact=event); the adaptive references "
          "locate every crossing. Scenes (those that declare bounces): " + scenes + ".",
          cases, figures, {}, report_tables};
}

}  // namespace solverlab
