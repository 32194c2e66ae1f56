// What a step costs, counted: f-evaluations through System's count and allocations through
// the counting operator new (step_cost.h).
#include "experiments/metrics/step_cost.h"

#include <algorithm>

#include "solvers/registry.h"
#include "solvers/system.h"
#include "support/allocation_counter.h"

namespace solverlab {

int start_up_steps(const SolverProperties& p) { return std::max(1, p.steps); }

std::vector<long> f_evals_of_each_step(Solver& solver, const Problem& problem, double h, int steps) {
  System sys(problem);
  State s1 = problem.initial_state(), s2 = s1;
  solver.reset(sys, 0, s1, h);
  std::vector<long> counts;
  for (int n = 0; n < steps; ++n) {
    const long before = sys.f_evals();
    if (!solver.step(sys, n * h, s1, h, s2).ok) break;
    counts.push_back(sys.f_evals() - before);
    s1.swap(s2);
  }
  return counts;
}

bool allocates_by_design(const std::string& spec, const Problem& problem) {
  return make_solver(spec)->properties().iterates_to_convergence && problem.jacobian_is_sparse() &&
         problem.acceleration_jacobian_bandwidth() < 0;
}

std::optional<long> step_loop_allocations(Solver& solver, const Problem& problem, double h, int steps) {
  if (!AllocationCounter::counting_installed()) return std::nullopt;
  System sys(problem);
  State s1 = problem.initial_state(), s2 = s1;
  double t = 0;
  solver.reset(sys, t, s1, h);
  solver.step(sys, t, s1, h, s2);
  AllocationCounter counter;
  for (int i = 0; i < steps; ++i) {
    s1.swap(s2);
    t += h;
    solver.step(sys, t, s1, h, s2);
  }
  return counter.count();
}

}  // namespace solverlab
