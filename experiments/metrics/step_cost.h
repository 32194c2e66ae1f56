// What a step costs, counted, for the f-evaluation and allocation checks (`solverlab check`,
// tests/solver_facts_test.cpp, tests/step_allocation_test.cpp).
#pragma once

#include <optional>
#include <vector>

#include "problems/problem.h"
#include "solvers/solver.h"

namespace solverlab {

// The f-evaluations (f and accelerations, System's count) of each of `steps` steps of h from
// reset() on `problem`, not those of reset() itself; fewer when a step fails.
std::vector<long> f_evals_of_each_step(Solver& solver, const Problem& problem, double h, int steps);
// The steps before a solver's declared f-evaluations per step hold: a k-step method's k - 1
// starting steps and one more, in which a one-step method may fill a cache (odeint's velocity
// Verlet evaluates a1 in its first step, velocity-verlet too after a reset): max(1, steps).
int start_up_steps(const SolverProperties& properties);
// Allocations in `steps` steps of h after the first (from reset()) on `problem`; nullopt when
// this program does not count allocations (AllocationCounter::counting_installed()).
std::optional<long> step_loop_allocations(Solver& solver, const Problem& problem, double h, int steps = 20);
// Eigen's SparseLU allocates inside factorize(): the implicit solvers' full-state sparse path
// is documented as allocating (solvers/newton.h); a problem with a band acceleration Jacobian
// takes the velocity-reduced band path, which must not.
bool allocates_by_design(const std::string& spec, const Problem& problem);

}  // namespace solverlab
