// stability — the largest stable dt of every fixed-step solver (experiments/metrics/stability.h:
// over a fixed number of steps, unstable when a perturbation on the scene's linearisation
// along the run grows faster than under the exact flow by more than 1e-3 per step; a run
// that ran away is not stable either; a failed step is a numerical failure, kept apart),
// per step and per f-evaluation, beside the limit from the method's stability function
// (experiments/metrics/stability_theory.h).
// Scenes: every scene that declares stability configurations (experiments/suite_use.h), of two
// kinds:
//   linear test scenes (Problem::test_eigenvalue(): dahlquist y' = lambda y, the harmonic
//     oscillator with lambda = i omega): the limit is the stability interval h |lambda| along
//     lambda's ray, beside theory (the symplectic methods 2 on the imaginary axis, rk4 2 sqrt 2,
//     rk3 sqrt 3; euler and midpoint have none there, Hairer & Wanner II, IV.2), drawn as bars,
//     one group per configuration;
//   sweeps of a nonlinear scene (the rope chain over masses x stiffness): the limit against
//     the highest frequency omega_max, where explicit methods follow dt = c / omega_max (the
//     fixed-step solvers with a dense Jacobian left out there for cost, see
//     skipped_on_sweeps).
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/metrics/stability.h"
#include "experiments/solver_groups.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

const CsvRow header = {"scene", "solver", "family", "steps", "omega_max", "max_stable_dt",
                       "omega_max_dt", "theory_omega_max_dt", "theory_source",
                       "limit_above_search", "bounded_by_failure", "no_interval",
                       "growth_at_half_limit", "failure_dt", "dt_max_searched", "f_evals_per_step",
                       "omega_max_dt_per_f_eval", "theory_omega_max_dt_per_f_eval", "jacobian_spectral_radius",
                       "omega_max_estimated", "bounded_by_runaway", "failure", "verdict"};
// Left out on the sweeps of nonlinear scenes, where their searches cost far more than all the
// others together: the steppers that factor a dense Jacobian every step
// (SolverProperties::dense_jacobian; GSL's implicit ones). They are measured on the linear
// test scenes.
bool skipped_on_sweeps(const std::string& solver) {
  return make_solver(solver)->properties().dense_jacobian;
}

struct StabilityScene {
  std::string table;  // stability-<problem>
  Scene scene;        // the declared settings, then the configuration's
  bool linear;        // a linear test scene (bars), else a sweep (a curve against omega_max)
};

std::vector<StabilityScene> scenes(bool quick) {
  std::vector<StabilityScene> all;
  for (const auto& d : declared_scenes(&SuiteUse::stability))
    for (const auto& config : quick && !d.use.quick.empty() ? d.use.quick : d.use.full) {
      // The configuration's settings replace the declared ones of the same name.
      Scene scene = d.scene;
      const auto key = [](const std::string& kv) { return kv.substr(0, kv.find('=')); };
      std::erase_if(scene.settings, [&](const std::string& kv) {
        return std::any_of(config.begin(), config.end(), [&](const std::string& c) { return key(c) == key(kv); });
      });
      scene.settings.insert(scene.settings.end(), config.begin(), config.end());
      all.push_back({"stability-" + scene.table_name(), scene, make_scene(scene)->test_eigenvalue().has_value()});
    }
  return all;
}

// "λ = -1", "λ = i", "λ = 2i", "λ = -1+2i": a configuration's eigenvalue, for labels.
std::string lambda_text(const Scene& scene) {
  const auto z = *make_scene(scene)->test_eigenvalue();
  const auto part = [](double x, const char* unit) {
    return (std::abs(x) == 1 && *unit ? std::string(x < 0 ? "-" : "") : format_significant(x, 3)) + unit;
  };
  std::string text = z.real() != 0 ? part(z.real(), "") : "";
  if (z.imag() != 0) text += (z.real() != 0 && z.imag() > 0 ? "+" : "") + part(z.imag(), "i");
  return "λ = " + text;
}

bool is_linear(const CsvTable& t) {
  return !t.rows.empty() && make_scene(Scene::from_label(t.row(0).text("scene")))->test_eigenvalue().has_value();
}

long solver_index(const std::string& solver) {
  const auto& r = solver_registry();
  return std::find_if(r.begin(), r.end(), [&](const SolverEntry& e) { return e.name == solver; }) - r.begin();
}

std::string optional_number(const std::optional<double>& x) {
  return x ? csv_number(*x) : missing_value;
}

std::vector<Case> cases(const SuiteConfig& config) {
  // (scene, solver) pairs; each sweep solver-major, so each solver's rows are one curve.
  std::vector<std::pair<StabilityScene, std::string>> pairs;
  const auto all_scenes = scenes(config.quick);
  for (auto s = all_scenes.begin(); s != all_scenes.end();) {
    const auto end = std::find_if(s, all_scenes.end(), [&](const auto& x) { return x.table != s->table; });
    const size_t first = pairs.size();
    for (; s != end; ++s)
      for (const auto& solver : solvers_for(*make_scene(s->scene), SolverKind::fixed_step))
        if (s->linear || !skipped_on_sweeps(solver)) pairs.push_back({*s, solver});
    if (!pairs.empty() && !pairs[first].first.linear)
      std::stable_sort(pairs.begin() + long(first), pairs.end(), [](const auto& a, const auto& b) {
        return solver_index(a.second) < solver_index(b.second);
      });
  }
  std::vector<Case> all;
  for (const auto& pair : pairs) {
    const auto& [s, solver] = pair;  // named copies below: clang 14 cannot capture bindings
    Case c;
    c.id = "stability/" + s.scene.id() + "/" + solver;
    c.table = s.table;
    c.header = header;
    c.run = [s = pair.first, solver = pair.second] {
      const Stability r = stability({s.scene.problem, s.scene.settings, solver});
      const auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
      return std::vector<CsvRow>{
          {s.scene.label(), solver, solver_family(solver), std::to_string(r.steps),
           optional_number(r.omega_max), optional_number(r.max_stable_dt),
           optional_number(r.omega_max_dt),
           r.theory ? csv_number(r.theory->value) : missing_value,  // inf: none, written NA
           r.theory ? (std::isinf(r.theory->value) ? "A-stable on the ray by " : "") + r.theory->source
                    : missing_value,
           flag(r.limit_above_search), flag(r.bounded_by_failure), flag(r.no_interval),
           optional_number(r.growth_at_half), optional_number(r.failure_dt), csv_number(r.dt_max),
           r.f_evals_per_step ? std::to_string(*r.f_evals_per_step) : missing_value,
           optional_number(r.omega_max_dt_per_f_eval),
           r.theory && r.f_evals_per_step && std::isfinite(r.theory->value)
               ? csv_number(r.theory->value / *r.f_evals_per_step) : missing_value,
           optional_number(r.spectral_radius), flag(r.omega_max_estimated), flag(r.bounded_by_runaway),
           r.failure.empty() ? missing_value : r.failure, r.verdict}};
    };
    all.push_back(std::move(c));
  }
  return all;
}

// The kinds of a measured limit, each its own series of the linear figures: a limit, stable up to
// the search top (8), bounded by a numerical failure (no instability below it), bounded by a run
// that ran away (no linear growth below it). A method with no interval (growth at every dt) gets
// no point but the label "no interval".
struct LimitKind {
  const char* title;
  bool (*is)(const CsvRecord&);
};
const LimitKind limit_kinds[] = {
    {"stability limit",
     [](const CsvRecord& r) {
       return r.text("limit_above_search") == "0" && r.text("bounded_by_failure") == "0" &&
              r.text("no_interval") == "0" && r.text("bounded_by_runaway") == "0";
     }},
    {"stable up to the search top", [](const CsvRecord& r) { return r.text("limit_above_search") == "1"; }},
    {"numerical failure above (not an instability)", [](const CsvRecord& r) { return r.text("bounded_by_failure") == "1"; }},
    {"the run ran away above (no linear growth)",
     [](const CsvRecord& r) { return r.text("bounded_by_runaway") == "1" && r.text("no_interval") == "0"; }},
};

// One panel of a linear figure: the solvers down the y axis (the first at the top), per row its
// limit (column `value`, log x) as a point of its kind, the limit from theory (column `theory`)
// as a ring around it. Only kinds with a point in this panel are drawn (no empty legend entry).
Panel limits_panel(const CsvTable& t, const std::string& scene, const std::vector<std::string>& solvers,
                   const std::string& value, const std::string& theory, const std::string& per) {
  // x from the decade below half the smallest limit drawn (room for the labels) to 20, above
  // the search top's 8.
  double smallest = 1;
  for (const auto& r : t.records())
    for (const auto& column : {value, theory})
      if (r.text("scene") == scene && r.text("no_interval") == "0" && r.text(column) != missing_value &&
          r.number(column) > 0)
        smallest = std::min(smallest, r.number(column));
  const double x_min = std::pow(10.0, std::floor(std::log10(smallest / 2)));
  Panel p;
  p.title = lambda_text(Scene::from_label(scene)) + ", " + per;
  p.x.label = "largest stable h |λ| " + per, p.x.scale = Scale::log, p.x.min = x_min, p.x.max = 20;
  p.y.min = 0.3, p.y.max = double(solvers.size()) + 0.7;
  const auto place = [&](const std::string& solver) {
    return double(solvers.size() - size_t(std::find(solvers.begin(), solvers.end(), solver) - solvers.begin()));
  };
  for (const auto& s : solvers) p.y.tics.push_back({place(s), s});
  for (size_t k = 0; k < std::size(limit_kinds); ++k) {
    Series kind{.title = limit_kinds[k].title, .mark = Mark::points, .look = slot_look(int(k))};
    kind.look.point_size = 1.5;
    for (const auto& r : t.records())
      if (r.text("scene") == scene && limit_kinds[k].is(r) && r.text(value) != missing_value)
        kind.points.push_back({r.number(value), place(r.text("solver"))});
    if (!kind.points.empty()) p.series.push_back(std::move(kind));
  }
  Series known{.title = "limit from R(z) / step matrix", .mark = Mark::points, .look = highlight_look()};
  for (const auto& r : t.records())
    if (r.text("scene") == scene && r.text(theory) != missing_value && r.number(theory) > 0)
      known.points.push_back({r.number(theory), place(r.text("solver"))});
  if (!known.points.empty()) p.series.push_back(std::move(known));
  for (const auto& r : t.records())
    if (r.text("scene") == scene && r.text("no_interval") == "1")
      p.labels.push_back({.x = 1.3 * x_min, .y = place(r.text("solver")), .text = "no interval"});
  return p;
}

// Measured against theory, from the table: the largest relative difference among the rows
// with a limit (no flag) and a finite, positive theory value.
std::string agreement(const CsvTable& t) {
  double worst = -1;
  std::string where;
  long compared = 0;
  for (const auto& r : t.records()) {
    if (r.text("theory_omega_max_dt") == missing_value || r.text("omega_max_dt") == missing_value) continue;
    if (r.text("limit_above_search") == "1" || r.text("bounded_by_failure") == "1" || r.text("no_interval") == "1")
      continue;
    const double theory = r.number("theory_omega_max_dt");
    if (!(theory > 0)) continue;
    ++compared;
    const double d = std::abs(r.number("omega_max_dt") / theory - 1);
    if (d > worst) worst = d, where = r.text("solver") + " on " + r.text("scene");
  }
  if (compared == 0) return "No measured limit has a theory value to compare with.";
  return "Over the " + std::to_string(compared) + " measured limits with a theory value the largest "
         "difference is " + format_significant(100 * worst, 2) + " % (" + where + ").";
}

std::string steps_text(const CsvTable& t) {
  const auto steps = distinct(t, "steps");
  return steps.size() == 1 ? steps[0] : "varying";
}

std::string criterion_text(const CsvTable& t) {
  return "A run of " + steps_text(t) + " steps is unstable when, at any of 5 states along it, the solver's steps on "
         "the scene's linearisation y' = J y grow a perturbation faster than the exact flow by more than " +
         format_number(stability_growth_threshold) + " per step (last quarter's maximum against the second's), and "
         "not stable either when the run itself ran away; a failed step (Newton, library) is a numerical failure, "
         "not an instability. ";
}

// Per configuration of a linear test scene (a row of panels each), h |lambda| at the limit along
// its ray, per step (left) and per f-evaluation (right: what an explicit method pays for it).
Figure linear_figure(const CsvTable& t) {
  const auto configs = distinct(t, "scene");
  const auto solvers = distinct(t, "solver");
  std::string rays;
  for (size_t i = 0; i < configs.size(); ++i) rays += (i ? ", " : "") + lambda_text(Scene::from_label(configs[i]));
  const std::string problem = Scene::from_label(configs[0]).problem;
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.width = 1500;
  f.title = "Largest stable step on " + problem + " along " + rays + ", per step and per f-evaluation";
  f.caption = "Largest stable h |λ| (for an oscillator λ = i ω: ω dt) along the ray of " + rays +
              ", for every fixed-step solver, log scale: per step (left) and divided by the solver's f-evaluations "
              "per step (right; none for solvers whose count varies), a point per solver, with the limit from the "
              "method's stability function or step matrix as a black ring. A method with no stability interval has "
              "no point, only the label 'no interval'. " + criterion_text(t) + agreement(t);
  for (const auto& scene : configs) {
    f.panels.push_back(limits_panel(t, scene, solvers, "omega_max_dt", "theory_omega_max_dt", "per step"));
    f.panels.push_back(limits_panel(t, scene, solvers, "omega_max_dt_per_f_eval", "theory_omega_max_dt_per_f_eval",
                                    "per f-evaluation"));
  }
  f.columns = 2;
  f.shared_key = true;  // every panel's kinds have the same titles and looks
  f.height = 80 + int(configs.size()) * (140 + 22 * int(solvers.size()));
  return f;
}

// The kind of a solver's limits on a sweep, for its legend entry: "" a limit everywhere.
std::string kind_note(const CsvTable& t, const std::string& solver) {
  std::vector<std::string> notes;
  for (const auto& [column, note] : {std::pair{"no_interval", "no interval"},
                                     {"limit_above_search", "stable everywhere searched"},
                                     {"bounded_by_failure", "numerical failure above"}})
    for (const auto& r : t.records())
      if (r.text("solver") == solver && r.text(column) == "1") {
        notes.push_back(note);
        break;
      }
  return notes.empty() ? "" : " (" + join_words(notes) + ")";
}

// A sweep of a nonlinear scene: the limit against omega_max, a panel per family group
// (experiments/solver_groups.h) on the same axes, and the line dt = 2 / omega_max.
Figure sweep_figure(const CsvTable& t) {
  const std::string problem = Scene::from_label(t.row(0).text("scene")).problem;
  // Every panel on the same axes: the decades around every omega_max and limit of the table.
  double lo = INFINITY, hi = -INFINITY, dt_lo = INFINITY, dt_hi = -INFINITY;
  for (const auto& r : t.records()) {
    if (r.text("omega_max") != missing_value) lo = std::min(lo, r.number("omega_max")), hi = std::max(hi, r.number("omega_max"));
    if (r.text("max_stable_dt") != missing_value && r.number("max_stable_dt") > 0)
      dt_lo = std::min(dt_lo, r.number("max_stable_dt")), dt_hi = std::max(dt_hi, r.number("max_stable_dt"));
  }
  const auto decade_below = [](double v) { return std::pow(10.0, std::floor(std::log10(v))); };
  const auto decade_above = [](double v) { return std::pow(10.0, std::ceil(std::log10(v))); };
  Figure f;
  f.name = t.name;
  f.table = t.name;
  f.title = "Largest stable step against the highest frequency of " + problem;
  f.caption = "Largest stable dt on " + join_words(distinct(t, "scene")) +
              " against its highest frequency ω_max, log-log, a panel per family of solvers on the same axes. The "
              "dashed line dt = 2 / ω_max is the limit of a method stable up to ω h = 2 on a linear problem. A "
              "legend entry says when a solver's limit is of another kind: no interval (growth at every dt; drawn "
              "where it reaches the criterion's rate), stable everywhere searched (up to 8 / ω_max), or bounded by "
              "a numerical failure above it. " + criterion_text(t) + "On a nonlinear scene J changes along the run, "
              "so the limit is set by the largest spectral radius of J met (the table's jacobian_spectral_radius "
              "beside omega_max)." + coincidence_sentence(curves_of(t, "solver", "omega_max", "max_stable_dt"));
  // Room in each panel for the guide dt = 2 / omega_max: one solver fewer.
  for (const auto& g : family_groups(distinct(t, "solver"), max_curves_per_panel - 1)) {
    Panel p;
    p.title = g.title;
    p.x.label = "highest frequency ω_max (rad/s)", p.x.scale = Scale::log;
    p.y.label = "largest stable dt (s)", p.y.scale = Scale::log;
    if (lo <= hi) p.x.min = decade_below(lo), p.x.max = decade_above(hi);
    if (dt_lo <= dt_hi) p.y.min = decade_below(std::min(dt_lo, 2 / hi)), p.y.max = decade_above(std::max(dt_hi, 2 / lo));
    for (const auto& solver : g.solvers)
      p.series.push_back({.title = solver + kind_note(t, solver), .mark = Mark::line_and_points,
                          .look = solver_look(solver), .where = {{"solver", solver}}, .x = "omega_max",
                          .y = "max_stable_dt"});
    Series two{.title = "dt = 2 / ω_max", .mark = Mark::line, .look = reference_look()};
    if (lo <= hi)
      for (const double w : {lo, hi}) two.points.push_back({w, 2 / w});
    p.series.push_back(std::move(two));
    p.key = KeyPlace::below;
    f.panels.push_back(std::move(p));
  }
  f.columns = std::min<int>(3, int(f.panels.size()));
  const int rows = (int(f.panels.size()) + f.columns - 1) / f.columns;
  f.width = 100 + 450 * f.columns;
  f.height = 120 + 560 * rows;
  return f;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& [name, t] : tables)
    if (is_linear(t)) all.push_back(linear_figure(t));
  for (const auto& [name, t] : tables)
    if (!t.rows.empty() && !is_linear(t)) all.push_back(sweep_figure(t));
  return all;
}

// The report's summary: per solver and scene the measured limit (4 significant digits and
// its difference from theory; the CSV keeps every digit) and the limit from theory.
std::optional<CsvRecord> find_row(const CsvTable* t, const std::string& scene, const std::string& solver) {
  if (t)
    for (const auto& r : t->records())
      if (r.text("scene") == scene && r.text("solver") == solver) return r;
  return std::nullopt;
}

std::string measured_text(const std::optional<CsvRecord>& r) {
  if (!r) return "n/a";
  const std::string failure = r->text("failure") + " at omega_max dt=" +
                              (r->text("failure_dt") == missing_value ? missing_value
                               : format_significant(r->number("failure_dt") * r->number("omega_max"), 4));
  if (r->text("max_stable_dt") == missing_value)
    return r->text("failure_dt") == missing_value ? "unstable at every dt searched" : failure;
  if (r->text("limit_above_search") == "1") return "none found up to " + format_significant(r->number("omega_max_dt"), 4);
  const std::string limit = format_significant(r->number("omega_max_dt"), 4);
  if (r->text("bounded_by_failure") == "1") return "stable up to " + limit + "; " + failure;
  if (r->text("no_interval") == "1") return "no interval (growth at every dt; " + limit + " at 1e-3/step)";
  if (r->text("theory_omega_max_dt") == missing_value || !(r->number("theory_omega_max_dt") > 0)) return limit;
  const double d = 100 * (r->number("omega_max_dt") / r->number("theory_omega_max_dt") - 1);
  return limit + " (" + (d >= 0 ? "+" : "") + format_significant(d, 2) + " %)";
}

std::string theory_text(const std::optional<CsvRecord>& r) {
  if (!r) return "n/a";
  if (r->text("theory_source") == missing_value) return "not known";
  if (r->text("theory_omega_max_dt") == missing_value) return "none (" + r->text("theory_source") + ")";
  if (r->number("theory_omega_max_dt") == 0) return "0 (no interval)";
  return format_significant(r->number("theory_omega_max_dt"), 4);
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  // One pair of columns (measured, theory) per configuration of every linear test scene.
  std::vector<std::pair<const CsvTable*, std::string>> columns;
  std::vector<std::string> solvers;
  for (const auto& [name, t] : tables) {
    if (!is_linear(t)) continue;
    for (const auto& scene : distinct(t, "scene")) columns.push_back({&t, scene});
    for (const auto& s : distinct(t, "solver"))
      if (std::find(solvers.begin(), solvers.end(), s) == solvers.end()) solvers.push_back(s);
  }
  if (columns.empty()) return {};
  ReportTable r;
  r.title = "Stability limits";
  r.caption = "The largest stable h |λ| (for an oscillator λ = i ω: ω dt) on each linear test scene, measured "
              "(with its difference from theory), the same divided by the solver's f-evaluations per step (n/a where "
              "the count varies or there is no interval), and from the method's stability function R(z), characteristic "
              "polynomial or step matrix; n/a: the solver does not fit the problem (mechanical solvers on a "
              "first-order scene). " + criterion_text(*columns[0].first);
  r.header = {"solver"};
  for (const auto& [t, scene] : columns) {
    const Scene s = Scene::from_label(scene);
    r.header.push_back(s.problem + ", " + lambda_text(s));
    r.header.push_back("per f-evaluation");
    r.header.push_back("from theory");
  }
  for (const auto& s : solvers) {
    CsvRow row = {s};
    for (const auto& [t, scene] : columns) {
      const auto found = find_row(t, scene, s);
      row.push_back(measured_text(found));
      row.push_back(!found || found->text("omega_max_dt_per_f_eval") == missing_value || found->text("no_interval") == "1"
                        ? "n/a" : format_significant(found->number("omega_max_dt_per_f_eval"), 4));
      row.push_back(theory_text(found));
    }
    r.rows.push_back(row);
  }
  return {r};
}

}  // namespace

Experiment stability_experiment() {
  return {"stability", "Stability: the largest stable step",
          "Largest stable dt of every fixed-step solver (experiments/metrics/stability.h: growth per "
          "step over a fixed number of steps, numerical failures kept apart; bisection to 0.1 %) "
          "beside the limit from the method's stability function, on " +
              declared_text(declared_scenes(&SuiteUse::stability), [](const auto& d) {
                std::string configs;
                for (const auto& c : d.use.full) {
                  std::string words;
                  for (const auto& kv : c) words += (words.empty() ? "" : " ") + kv;
                  configs += (configs.empty() ? "" : "; ") + (words.empty() ? "its defaults" : words);
                }
                return configs + (d.use.quick.empty() ? "" : "; fewer with --quick");
              }) + ": linear test scenes along the ray of their eigenvalue, the others against their highest frequency.",
          cases, figures, {}, report_tables};
}

}  // namespace solverlab
