// The solvers solverlab knows, by name. Adding one is a new file in solvers/ that
// defines `SolverEntry my_method_solver()` and one line in solvers/solver_list.inc.
// From then on it is in `solverlab list`, in every experiment and in every test.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solvers/solver.h"
#include "support/errors.h"

namespace solverlab {

const std::vector<SolverEntry>& solver_registry();
const SolverEntry& find_solver(const std::string& name);  // throws UsageError
// Parses "name" or "name:key=value,key=value" and builds the solver.
std::unique_ptr<Solver> make_solver(const std::string& spec);
// Throws UsageError when the solver cannot run on the problem (Verlet on a
// non-mechanical problem), naming the problem and why.
void check_fits(const Solver& solver, const Problem& problem);

}  // namespace solverlab
