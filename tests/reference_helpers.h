// Shared by the reference tests: runs, errors against exact solutions, order fits.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"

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

// Least-squares slope of log(error) against log(dt).
inline double fitted_order(const std::vector<double>& dts, const std::vector<double>& errors) {
  const double n = double(dts.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < dts.size(); ++i) {
    const double x = std::log(dts[i]), y = std::log(errors[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace solverlab::testing
