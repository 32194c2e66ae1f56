#include "experiments/metrics/stability.h"

#include <cmath>

#include "support/json.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {

bool is_stable(const StabilityRequest& rq, double dt, double t_end) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  RunOptions options;
  options.dt = dt;
  options.t_end = t_end;
  options.shorten_last_step = true;
  options.blow_up_factor = stability_norm_factor;
  options.max_rel_energy_error = stability_energy_bound;
  return !simulate(*problem, *solver, options).failed;
}

void validate(const StabilityRequest& rq) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  check_fits(*solver, *problem);
  if (solver->is_adaptive())
    throw UsageError("stability searches dt: " + solver->name() + " is adaptive");
  if (!(rq.t_end > 0) || !std::isfinite(rq.t_end))
    throw UsageError("--t-end must be a positive finite number");
}

namespace {

struct Limit {
  std::optional<double> dt;
  bool above_search = false;
};

Limit largest_stable_dt(const StabilityRequest& rq, double dt_max, double t_end) {
  Limit limit;
  if (is_stable(rq, dt_max, t_end)) {
    limit.dt = dt_max;
    limit.above_search = true;
    return limit;
  }
  double unstable = dt_max, stable = 0;
  for (double dt = dt_max / 2; dt >= t_end * 1e-7; dt /= 2) {
    if (is_stable(rq, dt, t_end)) {
      stable = dt;
      break;
    }
    unstable = dt;
  }
  if (stable == 0) return limit;
  while ((unstable - stable) > stability_precision * stable) {
    const double mid = 0.5 * (stable + unstable);
    (is_stable(rq, mid, t_end) ? stable : unstable) = mid;
  }
  limit.dt = stable;
  return limit;
}

}  // namespace

Stability stability(const StabilityRequest& rq) {
  validate(rq);
  auto problem = make_problem(rq.problem, rq.settings);
  Stability s;
  s.solver = make_solver(rq.solver)->spec();
  const double omega = problem->highest_frequency();
  if (std::isfinite(omega) && omega > 0) s.omega_max = omega;
  s.dt_max = s.omega_max ? std::min(8 / omega, rq.t_end) : rq.t_end / 4;
  s.criterion = "unstable when, anywhere in [0, T]: a non-finite state, |s|_inf > " +
                format_number(stability_norm_factor) + " (1 + |s0|_inf)" +
                (problem->has_energy() ? ", |E - E0|/E_scale > " + format_number(stability_energy_bound)
                                       : std::string()) +
                ", or a failed step";
  const Limit at_t = largest_stable_dt(rq, s.dt_max, rq.t_end);
  const Limit at_4t = largest_stable_dt(rq, s.dt_max, 4 * rq.t_end);
  s.max_stable_dt = at_t.dt;
  s.max_stable_dt_4t = at_4t.dt;
  s.limit_above_search = at_t.above_search;
  if (at_t.dt && s.omega_max) s.omega_max_dt = *s.omega_max * *at_t.dt;
  s.horizon_dependent = at_t.dt && (!at_4t.dt || *at_4t.dt < 0.8 * *at_t.dt);
  return s;
}

std::string stability_json(const Stability& s) {
  JsonObject o;
  o.text("solver", s.solver).number("max_stable_dt", s.max_stable_dt);
  o.number("omega_max_dt", s.omega_max_dt).number("omega_max", s.omega_max);
  o.boolean("horizon_dependent", s.horizon_dependent);
  o.number("max_stable_dt_at_4T", s.max_stable_dt_4t);
  o.boolean("limit_above_search", s.limit_above_search).number("dt_max_searched", s.dt_max);
  o.text("criterion", s.criterion);
  return o.str();
}

}  // namespace solverlab
