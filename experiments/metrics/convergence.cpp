#include "experiments/metrics/convergence.h"

#include <algorithm>
#include <cmath>

#include "support/json.h"
#include "experiments/simulation.h"
#include "experiments/metrics/order_window.h"
#include "experiments/metrics/truth.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

std::vector<double> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> values;
  for (const auto& item : split_list(text)) values.push_back(parse_number_or_throw(item, what));
  return values;
}

std::vector<double> parse_dt_range(const std::string& text) {
  const auto a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw UsageError("--dt-range='" + text + "' must be LO:HI:N, e.g. 1e-3:1e-1:8");
  const auto lo = parse_number_list(text.substr(0, a), "dt-range")[0];
  const auto hi = parse_number_list(text.substr(a + 1, b - a - 1), "dt-range")[0];
  const auto n = parse_number_list(text.substr(b + 1), "dt-range")[0];
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi) || n != std::floor(n) || n < 2 || n > 1000)
    throw UsageError("--dt-range='" + text + "' needs 0 < LO < HI and an integer 2 <= N <= 1000");
  std::vector<double> dts;
  for (int i = 0; i < int(n); ++i) dts.push_back(lo * std::pow(hi / lo, double(i) / (n - 1)));
  return dts;
}

static std::vector<double> whole_steps(const std::vector<double>& dts, double t_end) {
  std::vector<double> r;
  for (double dt : dts) r.push_back(t_end / std::max(1.0, std::round(t_end / dt)));
  std::sort(r.begin(), r.end(), std::greater<>());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

void validate(const ConvergenceRequest& rq) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  check_fits(*solver, *problem);
  if (solver->is_adaptive())
    throw UsageError("converge sweeps dt: " + solver->name() + " is adaptive (use score --tol)");
  if (!(rq.t_end > 0) || !std::isfinite(rq.t_end))
    throw UsageError("--t-end must be a positive finite number");
  if (rq.dts.size() < 2) throw UsageError("converge needs at least 2 step sizes");
  // Each dt as given (before rounding to whole steps, which would turn 0 or -1 into T).
  for (double dt : rq.dts) step_count(RunOptions{dt, rq.t_end, rq.max_steps, true});
  for (double dt : whole_steps(rq.dts, rq.t_end)) step_count(RunOptions{dt, rq.t_end, rq.max_steps});
}

Convergence converge(const ConvergenceRequest& rq) {
  validate(rq);
  auto problem = make_problem(rq.problem, rq.settings);
  Convergence c;
  c.solver = make_solver(rq.solver)->spec();
  c.declared_order = make_solver(rq.solver)->order();
  const Truth& truth = truth_at(*problem, rq.t_end);
  c.truth = truth.kind;
  c.reference_error_bar = truth.error_bar;
  c.truth_sufficient = truth.sufficient;
  if (const auto period = problem->period()) c.horizon_periods = rq.t_end / period->value;
  c.dts = whole_steps(rq.dts, rq.t_end);
  for (double dt : c.dts) {
    auto solver = make_solver(rq.solver);
    const RunResult r = simulate(*problem, *solver, RunOptions{dt, rq.t_end, rq.max_steps});
    c.errors.push_back(r.failed ? NAN : (r.final_state - truth.state).lpNorm<Eigen::Infinity>());
    c.failures.push_back(r.failed ? r.failure : "");
    c.f_evals.push_back(r.f_evals);
  }
  const double scale = truth.state.lpNorm<Eigen::Infinity>();
  const OrderWindow w = order_window({c.dts, c.errors, c.declared_order, c.reference_error_bar,
                                      rq.t_end, scale});
  c.order = w.order;
  if (w.roundoff_from) {
    c.roundoff_dt = c.dts[*w.roundoff_from];
    double floor = INFINITY;
    for (double e : c.errors)
      if (std::isfinite(e)) floor = std::min(floor, e);
    c.roundoff_floor = floor;
  }
  for (size_t i = 0; i < c.dts.size(); ++i) {
    if (!w.in_window[i]) continue;
    c.window_dt_max = c.window_dt_max ? std::max(*c.window_dt_max, c.dts[i]) : c.dts[i];
    c.window_dt_min = c.window_dt_min ? std::min(*c.window_dt_min, c.dts[i]) : c.dts[i];
  }
  return c;
}

std::string convergence_json(const Convergence& c) {
  JsonObject window;
  window.number("dt_max", c.window_dt_max).number("dt_min", c.window_dt_min);
  JsonObject o;
  o.text("solver", c.solver).integer("declared_order", c.declared_order);
  o.numbers("dts", c.dts).numbers("errors", c.errors).texts_or_null("failures", c.failures);
  o.number("order", c.order).raw("window", window.str());
  o.number("roundoff_floor", c.roundoff_floor).number("roundoff_dt", c.roundoff_dt);
  o.text("truth", c.truth).number("reference_error_bar", c.reference_error_bar);
  o.boolean("truth_sufficient", c.truth_sufficient);
  return o.str();
}

}  // namespace solverlab
