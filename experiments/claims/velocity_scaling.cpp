#include "experiments/claims/velocity_scaling.h"

#include <algorithm>
#include <cmath>

#include "solvers/registry.h"
#include "solvers/system.h"
#include "support/errors.h"

namespace solverlab {

void scale_velocities_to_energy(const Problem& problem, State& s, double e0) {
  const Eigen::Index n = problem.position_count();
  State rest = s;
  rest.tail(s.size() - n).setZero();
  const double potential = problem.energy(rest), kinetic = problem.energy(s) - potential;
  const double wanted = e0 - potential;
  const double factor = wanted > 0 && kinetic > 0 ? std::sqrt(wanted / kinetic) : 0.0;
  s.tail(s.size() - n) *= factor;
}

ScaledRun velocity_scaled_run(const Problem& problem, const std::string& solver, double dt, double t_end) {
  if (!problem.has_energy() || !problem.has_exact() || problem.position_count() <= 0)
    throw UsageError("velocity scaling needs a mechanical problem with an energy and an exact solution");
  const long steps = std::lround(t_end / dt);
  if (steps < 1 || std::abs(double(steps) * dt - t_end) > 1e-9 * t_end)
    throw UsageError("velocity scaling: t_end must be a whole number of steps of dt");
  auto stepper = make_solver(solver);
  System sys(problem);
  State s1 = problem.initial_state(), s2 = s1;
  const double e0 = problem.energy(s1), scale = problem.energy_scale(s1);
  ScaledRun run;
  stepper->reset(sys, 0, s1, dt);
  for (long i = 0; i < steps; ++i) {
    const double t = double(i) * dt;
    if (!stepper->step(sys, t, s1, dt, s2).ok || !s2.allFinite()) {
      run.failed = true;
      break;
    }
    scale_velocities_to_energy(problem, s2, e0);
    stepper->after_constraint(sys, t + dt, s2, dt);  // a multistep method restarts from the changed state
    run.max_abs_rel_energy = std::max(run.max_abs_rel_energy, std::abs(problem.energy(s2) - e0) / scale);
    std::swap(s1, s2);
  }
  State exact(problem.dim());
  problem.exact(t_end, exact);
  run.final_state = s1;
  run.error = run.failed ? std::nan("") : (s1 - exact).lpNorm<Eigen::Infinity>();
  return run;
}

}  // namespace solverlab
