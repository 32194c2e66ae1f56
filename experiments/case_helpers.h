// Small pieces the experiments share: which solvers fit a problem, the scenes the
// experiments sweep, and figure-script fragments.
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "problems/problem.h"
#include "experiments/scene_uses.h"
#include "problems/registry.h"

namespace solverlab {

enum class SolverKind { fixed_step, adaptive, any };

// Names of the registered solvers of that kind that can run on the problem (in registry
// order), with their default options.
std::vector<std::string> solvers_for(const Problem& problem, SolverKind kind);
std::string solver_family(const std::string& spec);  // "hand-written", "odeint", "gsl"
// The course's headline methods up to a level, in registry order: how a crowded figure is
// thinned for the lecture, chosen from the declared properties (SolverProperties) and order.
// 1: the hand-written explicit one-step methods that are not symplectic, of the lowest and
// the highest order (Euler, RK4), and the time-reversible symplectic ones of the lowest order
// (velocity Verlet); 2 adds the hand-written explicit multistep ones (AB2, position Verlet);
// 3 every other hand-written symplectic one (symplectic Euler, implicit midpoint).
std::vector<std::string> showcase_solvers(int level);
// The trajectory figures' panels, in registry order: of the hand-written fixed-step methods,
// per kind (explicit or implicit, symplectic, time-reversible, multistep, fixed-point iterated)
// those of the lowest and the highest order, a multistep one with a one-step twin left to its
// twin (the same trajectory); and a library's adaptive explicit Runge-Kutta pair of the lowest
// order (the truth's and extrapolation aside).
std::vector<std::string> trajectory_panel_solvers();
// The first registered explicit one-step fixed-step solver of `order` that runs on the problem
// and is (or is not) symplectic: a pair of the same order that differ in that alone. Empty: none.
std::string first_explicit_one_step(const Problem& problem, int order, bool symplectic);

// A problem with settings, as the experiments name it: "kepler" or "rope-chain n=10".
struct Scene {
  std::string problem;
  std::vector<std::string> settings;
  std::string preset = {};    // SuiteUse::preset
  std::string label() const;  // problem and settings, for titles and ids
  // A label back as a scene (a table's scene column): "rope-chain masses=16 stiffness=1e4".
  static Scene from_label(const std::string& label);
  std::string id() const;     // label with spaces as '_'
  // What its tables are named after: "rope-chain", or "rope-chain-stiff" for a preset.
  std::string table_name() const { return preset.empty() ? problem : problem + "-" + preset; }
};

// A scene the suite runs, with one of its declarations (experiments/suite_use.h).
template <class T>
struct Declared {
  Scene scene;
  T use;
};

// Every registered scene that declares `member` (e.g. &SuiteUse::convergence), in registry
// order: how an experiment finds its scenes without naming one.
template <class T>
std::vector<Declared<T>> declared_scenes(std::optional<T> SuiteUse::*member) {
  std::vector<Declared<T>> all;
  for (const auto& entry : problem_registry())
    for (const auto& use : suite_uses(entry.name))
      if (use.*member) all.push_back({{entry.name, use.settings, use.preset}, *(use.*member)});
  return all;
}

// "kepler (1 period), rope-chain masses=10 (1 s)": the scenes with a text each, for summaries.
template <class T, class Text>
std::string declared_text(const std::vector<Declared<T>>& scenes, Text text) {
  std::string out;
  for (const auto& d : scenes) out += (out.empty() ? "" : ", ") + d.scene.label() + " (" + text(d) + ")";
  return out;
}

// The problem a scene names, with its settings.
std::unique_ptr<Problem> make_scene(const Scene& scene);

// One case per (sweep, fixed-step solver that fits its scene), in registry order: id
// "<experiment>/<scene id>/<solver>", table "<experiment>-<problem>". A sweep has a
// `scene`; `run(sweep, solver)` returns the case's rows.
template <class Sweep, class Run>
std::vector<Case> cases_per_scene_and_solver(const std::string& experiment, const std::vector<Sweep>& sweeps,
                                             const CsvRow& header, Run run) {
  std::vector<Case> all;
  for (const Sweep& s : sweeps) {
    auto problem = make_scene(s.scene);
    for (const auto& solver : solvers_for(*problem, SolverKind::fixed_step)) {
      Case c;
      c.id = experiment + "/" + s.scene.id() + "/" + solver;
      c.table = experiment + "-" + s.scene.table_name();
      c.header = header;
      c.run = [s, solver, run] { return run(s, solver); };
      all.push_back(std::move(c));
    }
  }
  return all;
}

// One figure per item whose table is present: draw(item, tables.at(table_of(item))), in the
// items' order (a table a shard did not produce draws nothing).
template <class Item, class TableOf, class Draw>
std::vector<Figure> figure_per_table(const std::vector<Item>& items, const Tables& tables, TableOf table_of, Draw draw) {
  std::vector<Figure> all;
  for (const auto& item : items)
    if (auto it = tables.find(table_of(item)); it != tables.end()) all.push_back(draw(item, it->second));
  return all;
}

// The last row of each value of `series` (its run's end: failure, where it stopped), in
// first-seen order.
std::vector<CsvRecord> last_row_per(const CsvTable& table, const std::string& series);


}  // namespace solverlab
