#include "solvers/registry.h"
#include "support/errors.h"
#include "support/names.h"

#include "solvers/adaptive_solver.h"

namespace solverlab {

#define SOLVERLAB_SOLVER(function) SolverEntry function();
#include "solvers/solver_list.inc"
#undef SOLVERLAB_SOLVER

const std::vector<SolverEntry>& solver_registry() {
  static const std::vector<SolverEntry> entries = {
#define SOLVERLAB_SOLVER(function) function(),
#include "solvers/solver_list.inc"
#undef SOLVERLAB_SOLVER
  };
  return entries;
}

const SolverEntry& find_solver(const std::string& name) {
  return find_by_name(solver_registry(), name, "solver");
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
  return solver;
}

Parameters tolerance_options(double default_tolerance) {
  Parameters p;
  p.real("rtol", default_tolerance, 0, 1, "", "relative tolerance").min_open = true;
  p.real("atol", default_tolerance, 0, 1, "", "absolute tolerance").min_open = true;
  return p;
}

void check_fits(const Solver& solver, const Problem& problem) {
  if (solver.needs_mechanical() && problem.position_count() == 0)
    throw UsageError("solver " + solver.name() + " needs a mechanical problem (state [q; v] "
                     "with accelerations) but " + problem.name() +
                     " is not one; use a first-order solver such as rk4");
  if (solver.needs_position_only_forces() && problem.forces_depend_on_velocity())
    throw UsageError("solver " + solver.name() + " needs forces that depend on positions only "
                     "but " + problem.name() + " has velocity-dependent forces; use "
                     "velocity-verlet or rk4");
}

}  // namespace solverlab
