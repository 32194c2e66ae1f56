// The order check every fixed-step solver passes: is the method the order it declares?
// The global error at t = 1 (max norm against the scene's exact solution) for
// dt = 1/20, 1/40, 1/80, 1/160, and the order fitted by least squares on log(error)
// against log(dt), which must equal Solver::order() within 0.15 -- two-sided, so a
// method that converges faster than it claims fails too (unlike odeint's own tests).
// tests/solver_order_test.cpp runs it over the whole registry on three scenes;
// examples/consumer/ runs it on an integrator registered at run time.
#pragma once

#include <string>
#include <vector>

namespace solverlab {

struct OrderCheck {
  std::string solver;   // the spec checked
  std::string problem;  // the scene, with its settings
  std::vector<double> dts, errors;  // an error is NaN where the run failed
  int declared_order = 0;
  double observed_order = 0;  // NaN when a run failed
  double tolerance = 0.15;
  bool passed = false;
  // One line: "heun on harmonic: observed order 2.003, declared 2 (tolerance 0.15): pass;
  // errors 0.0012 0.00031 7.6e-05 1.9e-05".
  std::string summary() const;
};

// Throws UsageError for an unknown problem or solver, a bad setting, a solver that does not
// fit the problem (check_fits) or a problem without an exact solution.
OrderCheck check_order(const std::string& problem, const std::vector<std::string>& settings,
                       const std::string& solver_spec);

// The max-norm error at t_end against the problem's exact solution; NaN when the run failed.
double exact_global_error(const std::string& problem, const std::vector<std::string>& settings,
                          const std::string& solver_spec, double dt, double t_end);

// Its fit: the least-squares slope of log(error) against log(dt).
double log_log_slope(const std::vector<double>& dts, const std::vector<double>& errors);

}  // namespace solverlab
