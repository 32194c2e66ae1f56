#include "reports/guide.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/case_helpers.h"
#include "experiments/metrics/work_precision.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {

namespace {

std::string problem_of(const std::string& scene) { return Scene::from_label(scene).problem; }
std::optional<double> number_in(const CsvRecord& r, const std::string& column) {
  return parse_number(r.text(column));
}

// The class of a scene label: the use declaring exactly these settings, else (a stability
// configuration such as "rope-chain masses=16 stiffness=1e4") the use declaring the stability
// sweep, else the problem's first use.
std::optional<SceneClass> class_of(const std::string& label) {
  const std::string problem = problem_of(label);
  for (const auto& entry : problem_registry()) {
    if (entry.name != problem || suite_uses(entry.name).empty()) continue;
    for (const auto& use : suite_uses(entry.name))
      if (Scene{entry.name, use.settings}.label() == label) return use.scene_class;
    for (const auto& use : suite_uses(entry.name))
      if (use.stability) return use.scene_class;
    return suite_uses(entry.name).front().scene_class;
  }
  return std::nullopt;
}

bool is_library(const std::string& family) { return family != "hand-written"; }

// Per solver, its cheapest run that met the target and, where none did, its closest one.
struct Evidence {
  std::map<std::string, GuideRun> met, closest;
  std::vector<std::string> order;  // solvers in first-seen (registry) order
  bool higher_is_better = false;   // a step target: a larger omega_max dt is closer
  bool by_wall = false;            // ranked by wall time (the timed searches)
  std::string horizon;             // "T = 10", "2000 steps"
  std::vector<std::string> pruned, drifting;
  void saw(const GuideRun& run, bool meets) {
    if (std::find(order.begin(), order.end(), run.solver) == order.end()) order.push_back(run.solver);
    if (meets) {
      auto it = met.find(run.solver);
      if (it == met.end() || run.cost < it->second.cost) met[run.solver] = run;
    } else if (std::isfinite(run.achieved)) {
      auto it = closest.find(run.solver);
      const bool closer = it == closest.end() || (higher_is_better ? run.achieved > it->second.achieved
                                                                   : run.achieved < it->second.achieved);
      if (closer) closest[run.solver] = run;
    }
  }
};

// (scene, target) -> evidence, in the order scenes were first seen.
struct Gathered {
  std::vector<std::pair<std::string, GuideTarget>> keys;
  std::map<std::pair<std::string, std::string>, Evidence> evidence;  // (scene, target text)
  Evidence& at(const std::string& scene, const GuideTarget& target) {
    const auto key = std::make_pair(scene, target.text());
    if (!evidence.count(key)) keys.push_back({scene, target});
    auto& e = evidence[key];
    e.higher_is_better = target.kind == TargetKind::step;
    return e;
  }
};

std::vector<GuideTarget> targets_of(const std::string& scene, TargetKind kind) {
  std::vector<GuideTarget> out;
  if (const auto c = class_of(scene))
    for (const auto& t : guide_targets(*c))
      if (t.kind == kind) out.push_back(t);
  return out;
}

std::string setting_text(const CsvRecord& r) {
  if (r.text("dt") != missing_value && !r.text("dt").empty()) return "dt=" + csv_significant(r.text("dt"), 3);
  return "tol=" + csv_significant(r.text("tol"), 3);
}

std::optional<long> count_in(const CsvRecord& r, const std::string& column) {
  const auto x = number_in(r, column);
  return x ? std::optional<long>(std::lround(*x)) : std::nullopt;
}

// The energy experiment's class of each (scene, solver): its long run's last row.
std::map<std::pair<std::string, std::string>, std::string> energy_classes(const Tables& tables) {
  std::map<std::pair<std::string, std::string>, std::string> out;
  for (const auto& [name, t] : tables) {
    if (!name.starts_with("energy-") || t.column("energy_class") < 0) continue;
    for (const auto& r : t.records())
      if (r.text("last") == "1") out[{r.text("scene"), r.text("solver")}] = r.text("energy_class");
  }
  return out;
}

std::string horizon_text(double t_end) { return "T = " + format_significant(t_end, 3); }

// error and energy: the guide experiment's cheapest searches, timed.
void gather_searches(const Tables& tables, Gathered& g) {
  const auto classes = energy_classes(tables);
  for (const auto& [name, t] : tables) {
    if (!name.starts_with(guide_table_prefix) || t.column("wall_seconds_median") < 0) continue;
    for (const auto& r : t.records()) {
      const bool energy = r.text("metric") == "max_rel_energy_error";
      const auto bound = number_in(r, "target");
      if (!bound) continue;
      std::optional<GuideTarget> target;
      for (const auto& candidate : targets_of(r.text("scene"), energy ? TargetKind::energy : TargetKind::error))
        if (candidate.bound == *bound) target = candidate;
      if (!target) continue;
      const auto error = number_in(r, "error");
      GuideRun run{r.text("solver"), r.text("family"), setting_text(r), error.value_or(INFINITY),
                   number_in(r, "f_evals").value_or(INFINITY)};
      run.wall = number_in(r, "wall_seconds_median");
      run.wall_min = number_in(r, "wall_seconds_min");
      run.wall_max = number_in(r, "wall_seconds_max");
      run.jac_evals = count_in(r, "jac_evals");
      run.factorisations = count_in(r, "factorisations");
      const bool met = r.text("met") == "1" && run.wall.has_value();
      Evidence& e = g.at(r.text("scene"), *target);
      e.by_wall = true;
      if (const auto T = number_in(r, "t_end")) e.horizon = horizon_text(*T);
      if (!r.text("pruned").empty()) {
        e.pruned.push_back(run.solver);
        continue;
      }
      if (energy) {
        const auto it = classes.find({r.text("scene"), run.solver});
        run.energy_class = it == classes.end() ? "" : it->second;
        // The properties that hold on this scene's forces (holds_for): none of the geometric
        // ones with velocity-dependent forces.
        const auto p = holds_for(find_solver(run.solver).properties,
                                 force_type(*make_scene(Scene::from_label(r.text("scene")))));
        run.why = run.energy_class == "BOUNDED"
                      ? std::string("bounded energy") + (p.symplectic        ? " (symplectic)"
                                                         : p.time_reversible ? " (time-reversible)"
                                                                             : "")
                      : "energy " + (run.energy_class.empty() ? std::string("not classified") : run.energy_class);
        if (met && run.energy_class != "BOUNDED") {
          e.drifting.push_back(run.solver + " (" + (run.energy_class.empty() ? "not classified" : run.energy_class) + ")");
          e.saw(run, false);
          continue;
        }
      } else {
        run.why = "error " + format_significant(run.achieved, 2) + " at " + run.setting;
      }
      e.saw(run, met);
    }
  }
}

// Median f-evaluations per step of each solver's work-precision runs on the scenes of this
// problem and class (the stiff preset's runs for a stiff configuration: Newton's work grows
// with the stiffness).
std::map<std::string, double> evals_per_step(const Tables& tables, const std::string& problem, SceneClass c) {
  std::map<std::string, std::vector<double>> per;
  for (const auto& [name, t] : tables) {
    if (!name.starts_with("work-precision-") || name.starts_with("work-precision-time-")) continue;
    for (const auto& r : t.records()) {
      if (problem_of(r.text("scene")) != problem || class_of(r.text("scene")) != c) continue;
      const auto steps = number_in(r, "steps"), evals = number_in(r, "f_evals");
      if (steps && evals && *steps > 0) per[r.text("solver")].push_back(*evals / *steps);
    }
  }
  std::map<std::string, double> out;
  for (auto& [solver, v] : per) {
    std::sort(v.begin(), v.end());
    out[solver] = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  }
  return out;
}

// step: the stability limits on the table's stiffest configuration (largest omega_max).
void gather_steps(const Tables& tables, Gathered& g) {
  for (const auto& [name, t] : tables) {
    if (!name.starts_with("stability-") || t.rows.empty() || t.column("omega_max") < 0) continue;
    std::string stiffest;
    double omega = -1;
    for (const auto& r : t.records())
      if (const auto w = number_in(r, "omega_max"); w && *w > omega) omega = *w, stiffest = r.text("scene");
    if (targets_of(stiffest, TargetKind::step).empty()) continue;
    const auto per_step = evals_per_step(tables, problem_of(stiffest), *class_of(stiffest));
    for (const auto& r : t.records()) {
      if (r.text("scene") != stiffest) continue;
      const bool none = r.text("no_interval") == "1", above = r.text("limit_above_search") == "1";
      const double limit = none ? 0 : number_in(r, "omega_max_dt").value_or(0);
      // What a step target costs the user: f-evaluations per unit of omega_max t when the
      // solver steps at its own limit, f per step / (omega_max dt). A method whose steps are
      // dearer but longer (implicit, or gsl-rk4's two half-steps a step) is charged for both.
      const auto cost = per_step.find(r.text("solver"));
      GuideRun run{r.text("solver"), r.text("family"), stiffest, limit,
                   cost == per_step.end() || !(limit > 0) ? INFINITY : cost->second / limit};
      const auto& p = find_solver(run.solver).properties;
      run.why = above ? std::string("stable at every step searched (omega_max dt up to ") +
                            format_significant(limit, 3) + ")" + (p.a_stable ? ": A-stable" : "")
                : none ? "no stability interval"
                       : "stable to omega_max dt = " + format_significant(limit, 3);
      if (cost != per_step.end() && limit > 0)
        run.why += "; " + format_significant(cost->second, 3) + " f-evaluations a step: " +
                   format_significant(run.cost, 3) + " per unit of omega_max t" + (above ? " at most" : "");
      for (const auto& target : targets_of(stiffest, TargetKind::step)) {
        Evidence& e = g.at(stiffest, target);
        if (t.column("steps") >= 0)
          if (const auto n = number_in(r, "steps")) e.horizon = std::to_string(std::lround(*n)) + " steps";
        e.saw(run, !none && limit >= target.bound && std::isfinite(run.cost));
      }
    }
  }
}

// The bounce study's horizon of a scene (experiments/suite_use.h, BounceStudy).
std::string contact_horizon(const std::string& scene) {
  const std::string problem = problem_of(scene);
  for (const auto& entry : problem_registry())
    if (entry.name == problem)
      for (const auto& use : suite_uses(entry.name))
        if (use.bounces) return horizon_text(use.bounces->horizon.in_time(*make_problem(problem, use.settings)));
  return "T not declared";
}

// contact: every impact of the exact law (impacts_exact, up to the one that rests the ball)
// within the bound, and the run made exactly those: one that rested early or bounced on past
// the law's rest has an impact with no partner and meets no target.
void gather_contacts(const Tables& tables, Gathered& g) {
  for (const auto& [name, t] : tables) {
    const std::string suffix = "-bounces";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string scene = name.substr(0, name.size() - suffix.size());
    struct Run {
      GuideRun run;
      int impacts = 0, impacts_exact = 0;
      bool failed = false;
    };
    std::vector<Run> runs;
    std::map<std::string, size_t> index;  // solver, contact, dt, tol -> run
    for (const auto& r : t.records()) {
      const std::string key = r.text("solver") + "|" + r.text("contact") + "|" + r.text("dt") + "|" + r.text("tol");
      if (!index.count(key)) {
        index[key] = runs.size();
        runs.push_back({{r.text("solver"), r.text("family"), "contact=" + r.text("contact") + " " + setting_text(r),
                         0, r.number("f_evals")}});
        runs.back().run.why = r.text("contact") == "event" ? "impacts located between steps (event contact)"
                                                           : "the course's contact repair at the step's end";
      }
      Run& run = runs[index[key]];
      const auto e = number_in(r, "t_error");
      if (!r.text("failure").empty()) run.failed = true;
      run.impacts_exact = int(number_in(r, "impacts_exact").value_or(0));
      if (r.number("k") >= 1) ++run.impacts;
      if (e && r.number("k") >= 1 && r.number("k") <= run.impacts_exact) run.run.achieved = std::max(run.run.achieved, *e);
    }
    for (const auto& target : targets_of(scene, TargetKind::contact)) {
      g.at(scene, target).horizon = contact_horizon(scene);
      for (const auto& r : runs) {
        GuideRun mine = r.run;
        if (r.failed || r.impacts_exact == 0 || r.impacts != r.impacts_exact) mine.achieved = INFINITY;
        mine.why += r.impacts == r.impacts_exact
                        ? "; worst of all " + std::to_string(r.impacts) + " impact times " + format_significant(mine.achieved, 2) + " s"
                        : "; " + std::to_string(r.impacts) + " impacts against the law's " + std::to_string(r.impacts_exact);
        g.at(scene, target).saw(mine, std::isfinite(mine.achieved) && mine.achieved <= target.bound);
      }
    }
  }
}

// A candidate's rank: the median wall time of a timed row, else its f-evaluations.
double rank_of(const GuideRun& r, bool by_wall) { return by_wall ? r.wall.value_or(INFINITY) : r.cost; }

// The fastest (cheapest) candidate of a group (both groups: nullopt), the first seen on a tie
// of rank.
std::optional<GuideRun> fastest(const Evidence& e, std::optional<bool> library) {
  std::optional<GuideRun> best;
  for (const auto& solver : e.order) {
    const auto it = e.met.find(solver);
    if (it == e.met.end() || (library && is_library(it->second.family) != *library)) continue;
    if (!best || rank_of(it->second, e.by_wall) < rank_of(*best, e.by_wall)) best = it->second;
  }
  return best;
}

// The candidates tied with `pick` (of a group, or of both), in registry order.
std::vector<std::string> tied_with(const Evidence& e, const GuideRun& pick, std::optional<bool> library) {
  std::vector<std::string> out;
  for (const auto& solver : e.order) {
    const auto it = e.met.find(solver);
    if (it == e.met.end() || solver == pick.solver || (library && is_library(it->second.family) != *library))
      continue;
    if (guide_tied(pick, it->second, e.by_wall)) out.push_back(solver);
  }
  return out;
}

std::optional<GuideRun> closest(const Evidence& e, bool library) {
  std::optional<GuideRun> best;
  for (const auto& solver : e.order) {
    const auto it = e.closest.find(solver);
    if (it == e.closest.end() || is_library(it->second.family) != library) continue;
    const bool better = !best || (e.higher_is_better ? it->second.achieved > best->achieved
                                                     : it->second.achieved < best->achieved);
    if (better) best = it->second;
  }
  return best;
}

std::string seconds_text(double s) {
  return s < 1e-3 ? format_significant(s * 1e6, 3) + " us"
         : s < 1  ? format_significant(s * 1e3, 3) + " ms"
                  : format_significant(s, 3) + " s";
}

std::string cost_text(const GuideChoice& c, const GuideRun& r) {
  if (!std::isfinite(r.cost)) return "n/a";
  std::string text = format_cost({r.solver, r.cost, false}) + (c.target.kind == TargetKind::step ? " per omega_max t" : "");
  if (c.by_wall) {
    auto known = [](const std::optional<long>& n) { return n ? std::to_string(*n) : std::string("?"); };
    text += " / " + known(r.jac_evals) + " / " + known(r.factorisations);
  }
  return text;
}

std::string wall_text(const std::optional<GuideRun>& r) {
  if (!r || !r->wall) return "-";
  std::string text = seconds_text(*r->wall);
  if (r->wall_min && r->wall_max) text += " (" + seconds_text(*r->wall_min) + ".." + seconds_text(*r->wall_max) + ")";
  return text;
}

std::string list_text(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string choice_text(const std::optional<GuideRun>& r, const std::vector<std::string>& ties,
                        const std::optional<GuideRun>& miss, const GuideTarget& target) {
  if (r) return r->solver + " (" + r->setting + ")" + (ties.empty() ? "" : "; tie: " + list_text(ties));
  if (!miss) return "none ran";
  const std::string reached = target.kind == TargetKind::step ? "best omega_max dt " : "closest ";
  return "none met it (" + reached + format_significant(miss->achieved, 2) + ": " + miss->solver + ")";
}

// One sentence: the pick, what it is measured at, whom it ties with, and by how much it beats
// the fastest candidate outside the tie.
std::string why_text(const GuideChoice& c) {
  std::string why;
  if (!c.pick) {
    why = "no solver met the target";
  } else {
    why = c.pick->solver + ": " + c.pick->why;
    if (c.by_wall && c.pick->wall) why += ", " + seconds_text(*c.pick->wall) + " median";
    if (!c.ties.empty())
      why += std::string("; a tie (") + (c.by_wall ? "overlapping timing ranges" : "f-evaluations within the tie band") +
             ") with " + list_text(c.ties);
    if (c.runner_up) {
      const double ratio = c.by_wall ? *c.runner_up->wall / *c.pick->wall : c.runner_up->cost / c.pick->cost;
      if (std::isfinite(ratio))
        why += "; " + format_significant(ratio, 3) + (c.by_wall ? "x faster than " : "x fewer f-evaluations than ") +
               c.runner_up->solver;
    }
  }
  if (!c.drifting.empty())
    why += "; set aside, energy not BOUNDED (met the bound at " + c.horizon + " only): " + list_text(c.drifting);
  if (!c.pruned.empty()) why += "; pruned (over the search's time budget): " + list_text(c.pruned);
  return why;
}

}  // namespace

bool guide_tied(const GuideRun& a, const GuideRun& b, bool by_wall) {
  if (!by_wall)
    return a.cost == b.cost || (a.cost > 0 && b.cost > 0 && std::max(a.cost, b.cost) <= guide_cost_tie_factor * std::min(a.cost, b.cost));
  if (!a.wall_min || !a.wall_max || !b.wall_min || !b.wall_max) return a.wall == b.wall;
  return *a.wall_min <= *b.wall_max && *b.wall_min <= *a.wall_max;
}

std::string guide_criterion() {
  return "Each error and energy row picks the solver with the least median wall time over " +
         std::to_string(guide_repeats) +
         " timed runs, in one process, of its cheapest search's answer (the fewest steps, or the loosest tolerance, "
         "meeting the target at T), and lists as a tie every solver whose min..max range of those runs overlaps the "
         "pick's; a long-run energy row admits only methods whose energy the energy experiment classifies as "
         "BOUNDED; step rows, whose experiment is not timed, rank by f-evaluations per unit of omega_max t at each solver's own "
         "stability limit (f-evaluations a step over omega_max dt), and contact rows by the run's f-evaluations; "
         "f-evaluation counts within " + format_significant(100 * (guide_cost_tie_factor - 1), 2) +
         " % of each other are a tie.";
}

std::vector<GuideChoice> guide_choices(const Tables& tables) {
  Gathered g;
  gather_searches(tables, g);
  gather_steps(tables, g);
  gather_contacts(tables, g);
  std::vector<GuideChoice> out;
  for (const auto& [scene, target] : g.keys) {
    const Evidence& e = g.evidence.at({scene, target.text()});
    GuideChoice c{*class_of(scene), target, scene, e.horizon};
    c.by_wall = e.by_wall;
    c.hand = fastest(e, false);
    c.library = fastest(e, true);
    if (c.hand) c.hand_ties = tied_with(e, *c.hand, false);
    if (c.library) c.library_ties = tied_with(e, *c.library, true);
    if (!c.hand) c.hand_best_miss = closest(e, false);
    if (!c.library) c.library_best_miss = closest(e, true);
    c.pick = fastest(e, std::nullopt);
    if (c.pick) {
      c.ties = tied_with(e, *c.pick, std::nullopt);
      for (const auto& solver : e.order) {
        const auto it = e.met.find(solver);
        if (it == e.met.end() || solver == c.pick->solver ||
            std::find(c.ties.begin(), c.ties.end(), solver) != c.ties.end())
          continue;
        if (!c.runner_up || rank_of(it->second, e.by_wall) < rank_of(*c.runner_up, e.by_wall))
          c.runner_up = it->second;
      }
    }
    double fewest = INFINITY;
    for (const auto& solver : e.order)
      if (const auto it = e.met.find(solver); it != e.met.end() && it->second.cost < fewest)
        fewest = it->second.cost, c.fewest_f_evals = solver;
    c.candidates = int(e.order.size());
    c.met = int(e.met.size());
    c.drifting = e.drifting;
    c.pruned = e.pruned;
    c.why = why_text(c);
    out.push_back(std::move(c));
  }
  // Class order as declared, then targets in guide order, scenes as seen.
  std::stable_sort(out.begin(), out.end(), [](const GuideChoice& a, const GuideChoice& b) {
    return a.scene_class < b.scene_class;
  });
  return out;
}

std::string guide_decision_paragraph(const Tables& tables) {
  int timed = 0, tied = 0, flipped = 0, drift = 0;
  for (const auto& c : guide_choices(tables)) {
    if (!c.by_wall || !c.pick) continue;
    ++timed;
    tied += !c.ties.empty();
    flipped += c.fewest_f_evals != c.pick->solver;
    drift += !c.drifting.empty();
  }
  return "How the guide decides. " + guide_criterion() + " The searches are the guide experiment's (" +
         guide_pruning_rule() + "). In this run " + std::to_string(timed) + " timed rows have a pick: " +
         std::to_string(tied) + " of them are ties, in " + std::to_string(flipped) +
         " the solver with the fewest f-evaluations is not the pick, and " + std::to_string(drift) +
         " long-run rows set aside a drifting method that met the bound at T.";
}

std::vector<ReportTable> guide_tables(const Tables& tables) {
  std::vector<ReportTable> out;
  std::optional<SceneClass> current;
  for (const auto& c : guide_choices(tables)) {
    if (!current || *current != c.scene_class) {
      current = c.scene_class;
      ReportTable t;
      t.title = std::string("Which solver: ") + scene_class_name(c.scene_class);
      t.header = {"target", "scene", "T", "hand-written", "wall", "f / J / LU", "library", "wall", "f / J / LU",
                  "met", "why"};
      t.caption = guide_criterion() +
                  " Wall: median (min..max); f / J / LU: f-evaluations, Jacobian evaluations and LU factorisations of "
                  "the answer ('?': the library does not report its factorisations); a step row's cost is "
                  "f-evaluations per unit of omega_max t at the solver's own limit. 'tie': within the tie band of the group's pick. 'none met it': no run of "
                  "that group did (its closest in brackets; pruned searches are named in 'why', the rule above).";
      out.push_back(t);
    }
    out.back().rows.push_back({c.target.text(), c.scene, c.horizon.empty() ? "-" : c.horizon,
                               choice_text(c.hand, c.hand_ties, c.hand_best_miss, c.target),
                               wall_text(c.hand), c.hand ? cost_text(c, *c.hand) : "-",
                               choice_text(c.library, c.library_ties, c.library_best_miss, c.target),
                               wall_text(c.library), c.library ? cost_text(c, *c.library) : "-",
                               std::to_string(c.met) + " of " + std::to_string(c.candidates), c.why});
  }
  return out;
}

}  // namespace solverlab
