#include "experiments/case_helpers.h"

#include <algorithm>
#include <sstream>

#include "solvers/registry.h"
#include "support/errors.h"

namespace solverlab {

std::vector<std::string> solvers_for(const Problem& problem, SolverKind kind) {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) {
    auto solver = make_solver(e.name);
    if (kind == SolverKind::fixed_step && solver->is_adaptive()) continue;
    if (kind == SolverKind::adaptive && !solver->is_adaptive()) continue;
    try {
      check_fits(*solver, problem);
    } catch (const UsageError&) {
      continue;
    }
    names.push_back(e.name);
  }
  return names;
}

namespace {
// What the figures' choices read of a solver: its declared properties on position-only
// forces (the scenes the course draws these methods on) and its order. Solvers of one kind
// differ in their order alone.
struct Kind {
  bool hand_written, implicit, symplectic, time_reversible, multistep, iterated, adaptive, library_rk;
  bool operator==(const Kind&) const = default;
};
struct Traits {
  std::string name;
  Kind kind;
  int order;
  bool has_twin;  // a multistep method whose trajectory is a one-step method's (one_step_twin)
};

std::vector<Traits> solver_traits() {
  std::vector<Traits> all;
  for (const auto& e : solver_registry()) {
    const auto solver = make_solver(e.name);
    const SolverProperties p = holds_for(e.properties, ForceType::position_only);
    const bool hand_written = e.family == "hand-written";
    const bool library_rk = !hand_written && solver->is_adaptive() && !p.implicit && p.steps == 1 &&
                            !p.extrapolation && p.truth == TruthRole::none;
    all.push_back({e.name,
                   {hand_written, p.implicit, p.symplectic, p.time_reversible, p.steps > 1, p.iteration.has_value(),
                    solver->is_adaptive(), library_rk},
                   solver->order(), !p.one_step_twin.empty()});
  }
  return all;
}

// The lowest and the highest order among the solvers of `kind` (0, 0 when there is none).
std::pair<int, int> order_range(const std::vector<Traits>& all, const Kind& kind) {
  int low = 0, high = 0;
  for (const auto& t : all)
    if (t.kind == kind) {
      low = low == 0 ? t.order : std::min(low, t.order);
      high = std::max(high, t.order);
    }
  return {low, high};
}

// 1 Euler, RK4 and velocity Verlet: the hand-written explicit one-step methods, the
// non-symplectic ones of the lowest and the highest order and the time-reversible symplectic
// ones of the lowest order; 2 the hand-written explicit two-step ones (AB2, position Verlet);
// 3 every other hand-written symplectic one (symplectic Euler, implicit midpoint); 0 the rest.
int showcase_level(const Traits& t, const std::vector<Traits>& all) {
  const Kind& k = t.kind;
  if (!k.hand_written || k.adaptive) return 0;
  const bool plain_explicit = !k.implicit && !k.iterated;
  if (plain_explicit && !k.multistep) {
    const auto [low, high] = order_range(all, k);
    if (!k.symplectic && (t.order == low || t.order == high)) return 1;
    if (k.symplectic && k.time_reversible && t.order == low) return 1;
  }
  if (plain_explicit && k.multistep) return 2;
  return k.symplectic ? 3 : 0;
}
}  // namespace

std::vector<std::string> showcase_solvers(int level) {
  const auto all = solver_traits();
  std::vector<std::string> names;
  for (const auto& t : all)
    if (const int l = showcase_level(t, all); l >= 1 && l <= level) names.push_back(t.name);
  return names;
}

std::vector<std::string> trajectory_panel_solvers() {
  const auto all = solver_traits();
  std::vector<std::string> names;
  int library_order = 0;  // the lowest order of a library's adaptive explicit Runge-Kutta pair
  for (const auto& t : all)
    if (t.kind.library_rk) library_order = library_order == 0 ? t.order : std::min(library_order, t.order);
  for (const auto& t : all) {
    const bool hand_written = t.kind.hand_written && !t.kind.adaptive && !t.has_twin;
    const auto [low, high] = order_range(all, t.kind);
    if ((hand_written && (t.order == low || t.order == high)) || (t.kind.library_rk && t.order == library_order))
      names.push_back(t.name);
  }
  return names;
}

std::string first_explicit_one_step(const Problem& problem, int order, bool symplectic) {
  for (const auto& name : solvers_for(problem, SolverKind::fixed_step)) {
    const SolverEntry& e = find_solver(name);
    if (e.properties.implicit || holds_for(e.properties, force_type(problem)).symplectic != symplectic) continue;
    const auto s = make_solver(name);
    if (s->is_one_step() && order_for(*s, force_type(problem)) == order) return name;
  }
  return "";
}

std::string solver_family(const std::string& spec) {
  return find_solver(spec.substr(0, spec.find(':'))).family;
}

Scene Scene::from_label(const std::string& label) {
  std::istringstream words(label);
  Scene scene;
  words >> scene.problem;
  for (std::string kv; words >> kv;) scene.settings.push_back(kv);
  return scene;
}

std::string Scene::label() const {
  std::string s = problem;
  for (const auto& kv : settings) s += " " + kv;
  return s;
}

std::unique_ptr<Problem> make_scene(const Scene& scene) { return make_problem(scene.problem, scene.settings); }

std::string Scene::id() const {
  std::string s = label();
  for (char& c : s)
    if (c == ' ') c = '_';
  return s;
}

std::vector<CsvRecord> last_row_per(const CsvTable& table, const std::string& series) {
  std::vector<CsvRecord> out;
  for (const auto& name : distinct(table, series)) {
    const CsvRow* last = nullptr;
    for (const auto& row : table.rows)
      if (row[table.column_index(series)] == name) last = &row;
    if (last) out.push_back(table.record(*last));
  }
  return out;
}


}  // namespace solverlab
