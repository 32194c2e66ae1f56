#include "solvers/registry.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "support/errors.h"
#include "support/names.h"

#include "solvers/adaptive_solver.h"

namespace solverlab {

#define SOLVERLAB_SOLVER(function) SolverEntry function();
#include "solvers/solver_list.inc"
#undef SOLVERLAB_SOLVER

namespace {

std::deque<SolverEntry>& entries() {
  static std::deque<SolverEntry> all = {
#define SOLVERLAB_SOLVER(function) function(),
#include "solvers/solver_list.inc"
#undef SOLVERLAB_SOLVER
  };
  return all;
}

}  // namespace

const std::deque<SolverEntry>& solver_registry() { return entries(); }

const SolverEntry& find_solver(const std::string& name) {
  return find_by_name(solver_registry(), name, "solver");
}

const SolverEntry& register_solver(SolverEntry entry) {
  const std::string refused = "register_solver: cannot register solver '" + entry.name + "': ";
  if (entry.name.empty()) throw std::invalid_argument("register_solver: a solver needs a name");
  for (char c : entry.name)
    if (c == ':' || c == ',' || c == '=' || std::isspace(static_cast<unsigned char>(c)) ||
        std::iscntrl(static_cast<unsigned char>(c)))
      throw std::invalid_argument(refused + "a name may not hold white space, control "
                                  "characters, ':', ',' or '=' (a solver spec is name:key=value,...)");
  for (const auto& e : entries())
    if (e.name == entry.name)
      throw std::invalid_argument(refused + "the name is taken (by the " + e.family +
                                  " solver: " + e.summary + "); choose another");
  if (!entry.make) throw std::invalid_argument(refused + "it has no make function");
  if (!entry.properties.order.declared())
    throw std::invalid_argument(refused + "it declares no order (properties.order = 2, or a function of "
                                "its options): every order test and experiment reads it");
  if (!entry.options) entry.options = [] { return Parameters{}; };
  if (entry.family.empty()) entry.family = "registered";
  return entries().emplace_back(std::move(entry));
}

const SolverProperties& Solver::properties() const {
  static const SolverProperties undeclared;
  return entry_ ? entry_->properties : undeclared;
}

bool Solver::is_one_step() const { return properties().steps == 1; }

int Solver::order() const { return properties().order(options_); }

std::optional<int> Solver::f_evals_per_step() const {
  const SolverProperties& p = properties();
  if (is_adaptive() || p.iterates_to_convergence || !p.f_evals_per_step.declared()) return std::nullopt;
  return p.f_evals_per_step(options_);
}

SolverProperties holds_for(const SolverProperties& properties, ForceType type) {
  SolverProperties held = properties;
  const auto has = [type](const std::vector<ForceType>& types) {
    return std::find(types.begin(), types.end(), type) != types.end();
  };
  held.symplectic = properties.symplectic && has(properties.symplectic_for);
  held.time_reversible = properties.time_reversible && has(properties.time_reversible_for);
  return held;
}

int order_for(const Solver& solver, ForceType type) {
  const int lower = solver.properties().velocity_dependent_order;
  if (type == ForceType::velocity_dependent && lower > 0) return std::min(solver.order(), lower);
  return solver.order();
}

std::string order_condition(const Solver& solver, ForceType type) {
  const int order = order_for(solver, type);
  if (order == solver.order()) return "";
  return std::to_string(order) + " with " + force_type_name(type) + " forces (" + std::to_string(solver.order()) +
         " with position-only ones)";
}

std::string property_words(const SolverProperties& p) {
  std::string s = p.implicit ? "implicit" : "explicit";
  s += p.steps == 1 ? " one-step" : " " + std::to_string(p.steps) + "-step";
  if (p.symplectic) s += " symplectic";
  if (p.time_reversible) s += " time-reversible";
  if (p.a_stable) s += " A-stable";
  if (p.stability_function) s += " R(z)";
  if (!p.rho.empty()) s += " rho-sigma";
  if (!p.oscillator_trace.empty()) s += " step-matrix";
  if (p.step_doubling) s += " step-doubling";
  return s;
}

std::string Solver::spec() const {
  std::string s = name_;
  char sep = ':';
  for (const auto& p : options_.all()) {
    s += sep + p.name + "=" + p.text();
    sep = ',';
  }
  return s;
}

std::unique_ptr<Solver> make_solver(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const SolverEntry& entry = find_solver(name);
  Parameters options = entry.options();
  if (colon != std::string::npos) options.set_all(split_list(spec.substr(colon + 1)), "solver " + name);
  auto solver = entry.make(options);
  solver->name_ = name;
  solver->options_ = std::move(options);
  solver->entry_ = &entry;
  return solver;
}

Parameters tolerance_options(double default_tolerance) {
  Parameters p;
  p.real("rtol", default_tolerance, 0, 1, "", "relative tolerance").min_open = true;
  p.real("atol", default_tolerance, 0, 1, "", "absolute tolerance").min_open = true;
  return p;
}

void check_fits(const Solver& solver, const Problem& problem) {
  if (solver.properties().needs_mechanical && problem.position_count() == 0)
    throw UsageError("solver " + solver.name() + " needs a mechanical problem (state [q; v] "
                     "with accelerations) but " + problem.name() +
                     " is not one; use a first-order solver such as rk4");
  if (solver.properties().needs_position_only_forces && problem.forces_depend_on_velocity())
    throw UsageError("solver " + solver.name() + " needs forces that depend on positions only "
                     "but " + problem.name() + " has velocity-dependent forces; use "
                     "velocity-verlet or rk4");
}

}  // namespace solverlab
