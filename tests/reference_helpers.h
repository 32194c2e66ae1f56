// Shared by the reference tests: runs, errors against exact solutions, order fits.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "experiments/metrics/order_check.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "tests/test_problems.h"

namespace solverlab::testing {

inline bool has_problem(const std::string& name) {
  for (const auto& e : problem_registry())
    if (e.name == name) return true;
  return false;
}

inline std::vector<std::string> references(bool adaptive) {
  std::vector<std::string> names;
  for (const auto& e : solver_registry())
    if ((e.family == "odeint" || e.family == "gsl" || e.family == "sundials") && make_solver(e.name)->is_adaptive() == adaptive)
      names.push_back(e.name);
  return names;
}

// Max-norm error of a run against the problem's exact solution at t_end.
inline double final_error(const Problem& p, const std::string& spec, double dt, double t_end,
                          RunResult* out = nullptr) {
  auto solver = make_solver(spec);
  RunOptions o;
  o.dt = dt;
  o.t_end = t_end;
  RunResult r = simulate(p, *solver, o);
  State exact;
  p.exact(t_end, exact);
  if (out) *out = r;
  return r.failed ? INFINITY : (r.final_state - exact).lpNorm<Eigen::Infinity>();
}

// fitted_order: tests/test_problems.h.

}  // namespace solverlab::testing
