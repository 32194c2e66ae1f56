// Helpers shared by the solver tests: running a solver spec on a registered problem.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "experiments/metrics/order_check.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"

namespace solverlab::testing {

// Max-norm error against the exact solution at t_end.
inline double global_error(const std::string& problem_name, const std::vector<std::string>& settings,
                           const std::string& spec, double dt, double t_end) {
  return exact_global_error(problem_name, settings, spec, dt, t_end);
}

// Least-squares slope of log(error) against log(dt): the order check's fit
// (experiments/metrics/order_check.h).
inline double fitted_order(const std::vector<double>& dts, const std::vector<double>& errors) {
  return log_log_slope(dts, errors);
}

// Every fixed-step solver in the registry, with its default options.
inline std::vector<std::string> fixed_step_solvers() {
  std::vector<std::string> names;
  for (const auto& e : solver_registry())
    if (!make_solver(e.name)->is_adaptive()) names.push_back(e.name);
  return names;
}

// The default spec, then one per choice of each choice option and a few values (0, 1, 3)
// of the integer option that counts a declared iteration (backwind's iterations), one
// option changed at a time. (Newton's max_iterations does not change R: it is left alone.)
inline std::vector<std::string> option_variants(const SolverEntry& e) {
  std::vector<std::string> specs = {e.name};
  const Parameters options = e.options();  // named: all() refers into it
  for (const auto& o : options.all()) {
    if (!o.choices.empty()) {
      for (const auto& c : o.choices) specs.push_back(e.name + ":" + o.name + "=" + c);
    } else if (o.integer && e.properties.iteration && e.properties.iteration->option == o.name) {
      for (long k : {0L, 1L, 3L})
        if (k >= o.min && k <= o.max) specs.push_back(e.name + ":" + o.name + "=" + std::to_string(k));
    }
  }
  return specs;
}

// y' = -y whose f turns NaN after t = 0.5: a library must record a failure, not abort.
class NanAfterHalf final : public Problem {
 public:
  NanAfterHalf() : Problem(Parameters{}) {}
  std::string name() const override { return "nan-after-half"; }
  std::vector<std::string> component_names() const override { return {"y"}; }
  int dim() const override { return 1; }
  State initial_state() const override { return State::Ones(1); }
  void f(double t, const State& s, State& sdot) const override {
    sdot[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -s[0];
  }
};

}  // namespace solverlab::testing
