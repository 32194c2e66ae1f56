#include "experiments/metrics/order_check.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/line_fit.h"

namespace solverlab {

double exact_global_error(const std::string& problem_name, const std::vector<std::string>& settings,
                const std::string& solver_spec, double dt, double t_end) {
  auto problem = make_problem(problem_name, settings);
  if (!problem->has_exact())
    throw UsageError("problem " + problem_name + " has no exact solution to measure errors against");
  auto solver = make_solver(solver_spec);
  check_fits(*solver, *problem);
  RunOptions options;
  options.dt = dt;
  options.t_end = t_end;
  const RunResult r = simulate(*problem, *solver, options);
  if (r.failed) return std::nan("");
  State exact;
  problem->exact(t_end, exact);
  return (r.final_state - exact).lpNorm<Eigen::Infinity>();
}


double log_log_slope(const std::vector<double>& dts, const std::vector<double>& errors) {
  LineFit fit;
  for (size_t i = 0; i < dts.size() && i < errors.size(); ++i)
    fit.add(std::log(dts[i]), std::log(errors[i]));
  return fit.slope();
}

OrderCheck check_order(const std::string& problem, const std::vector<std::string>& settings,
                       const std::string& solver_spec) {
  OrderCheck c;
  c.solver = solver_spec;
  c.problem = problem;
  for (const auto& s : settings) c.problem += " " + s;
  c.declared_order = make_solver(solver_spec)->order();
  c.dts = {1.0 / 20, 1.0 / 40, 1.0 / 80, 1.0 / 160};
  bool failed = false;
  for (double dt : c.dts) {
    c.errors.push_back(exact_global_error(problem, settings, solver_spec, dt, 1.0));
    failed |= !std::isfinite(c.errors.back()) || !(c.errors.back() > 0);
  }
  c.observed_order = failed ? std::nan("") : log_log_slope(c.dts, c.errors);
  c.passed = std::abs(c.observed_order - c.declared_order) <= c.tolerance;
  return c;
}

std::string OrderCheck::summary() const {
  std::ostringstream out;
  out << std::setprecision(4) << solver << " on " << problem << ": observed order " << observed_order
      << ", declared " << declared_order << " (tolerance " << tolerance
      << "): " << (passed ? "pass" : "FAIL") << std::setprecision(2) << "; errors";
  for (double e : errors) out << " " << e;
  return out.str();
}

}  // namespace solverlab
