#include "experiments/metrics/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/json.h"

namespace solverlab {

StepVerdict stability_run(const StabilityRequest& rq, double dt) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  RunOptions options;
  options.dt = dt;
  options.t_end = double(rq.steps) * dt;
  options.shorten_last_step = true;  // N dt / dt may round to N +- 1e-16
  options.blow_up_factor = stability_norm_factor;
  const long n = rq.steps;
  double early = 0, late = 0;  // max a_n over (N/4, N/2] and (3N/4, N]
  State previous = problem->initial_state();
  const auto observe = [&](long i, double, const State& s) {
    if (i == 0) return;
    const double a = (s - previous).lpNorm<Eigen::Infinity>();
    previous = s;
    if (4 * i > n && 2 * i <= n) early = std::max(early, a);
    if (4 * i > 3 * n) late = std::max(late, a);
  };
  const RunResult run = simulate(*problem, *solver, options, observe);
  StepVerdict v;
  if (run.failed) {
    const bool blow_up = run.failure.rfind("blow-up", 0) == 0;
    v.verdict = blow_up ? RunVerdict::unstable : RunVerdict::failed;
    v.growth = blow_up ? std::numeric_limits<double>::infinity() : std::nan("");
    v.failure = run.failure;
    return v;
  }
  // A motion that is exactly 0 early and not late has grown from nothing; 0 and 0 is rest.
  v.growth = late == 0 ? 0 : early == 0 ? std::numeric_limits<double>::infinity()
                                        : std::log(late / early) / (0.5 * double(n));
  v.verdict = v.growth > stability_growth_threshold ? RunVerdict::unstable : RunVerdict::stable;
  return v;
}

void validate(const StabilityRequest& rq) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  check_fits(*solver, *problem);
  if (solver->is_adaptive())
    throw UsageError("stability searches dt: " + solver->name() + " is adaptive");
  if (rq.steps < 100)
    throw UsageError("--steps must be at least 100 (the growth is read over the second half), got " +
                     std::to_string(rq.steps));
}

namespace {

// Runs left after the halving that finds a stable dt: the bisection from a factor 2 down
// to stability_precision, and the two runs at half and a quarter of the limit.
long runs_after_bracket() { return long(std::ceil(std::log2(1 / stability_precision))) + 2; }

struct Search {
  Stability& s;
  const StabilityRequest& rq;
  const ProgressReport& progress;
  bool upper_failed = false;
  long runs = 0;

  // Before a run: the runs done and those left, this one included (an estimate until the
  // bracket is found: one more halving, then runs_after_bracket()).
  void report(double dt, long left) {
    if (progress) progress(runs, runs + left, "dt=" + format_significant(dt, 4));
  }

  // The run's verdict, keeping the smallest dt that failed numerically.
  RunVerdict run(double dt, long left) {
    report(dt, left);
    ++runs;
    const StepVerdict v = stability_run(rq, dt);
    if (v.verdict == RunVerdict::failed && (!s.failure_dt || dt < *s.failure_dt)) {
      s.failure_dt = dt;
      s.failure = v.failure;
    }
    return v.verdict;
  }

  void largest_stable_dt() {
    if (run(s.dt_max, 1 + 1 + runs_after_bracket()) == RunVerdict::stable) {
      s.max_stable_dt = s.dt_max;
      s.limit_above_search = true;
      return;
    }
    double upper = s.dt_max, stable = 0;
    upper_failed = s.failure_dt.has_value();
    for (int halving = 1; halving <= 30; ++halving) {
      const double dt = s.dt_max * std::ldexp(1.0, -halving);
      const RunVerdict v = run(dt, 1 + runs_after_bracket());
      if (v == RunVerdict::stable) {
        stable = dt;
        break;
      }
      upper = dt;
      upper_failed = v == RunVerdict::failed;
    }
    if (stable == 0) return;
    while (upper - stable > stability_precision * stable) {
      const double mid = 0.5 * (stable + upper);
      const long bisections = long(std::ceil(std::log2((upper - stable) / (stability_precision * stable))));
      const RunVerdict v = run(mid, std::max(1L, bisections) + 2);
      if (v == RunVerdict::stable) {
        stable = mid;
      } else {
        upper = mid;
        upper_failed = v == RunVerdict::failed;
      }
    }
    s.max_stable_dt = stable;
    s.bounded_by_failure = upper_failed;
  }
};

}  // namespace

std::string stability_verdict(const Stability& s) {
  const auto at = [&](double dt) {
    return "dt=" + format_significant(dt, 4) +
           (s.omega_max ? " (omega_max dt=" + format_significant(*s.omega_max * dt, 4) + ")" : "");
  };
  const std::string failed = s.failure_dt ? s.failure + " at " + at(*s.failure_dt) : "";
  const bool a_stable = s.theory && std::isinf(s.theory->value);
  if (!s.max_stable_dt)
    return s.failure_dt ? "no stable dt found; " + failed : "unstable at every dt searched";
  if (s.limit_above_search)
    return "none found up to " + at(s.dt_max) +
           (a_stable ? " (A-stable along this ray: |R| <= 1 by " + s.theory->source + ")" : "");
  if (s.bounded_by_failure)
    return "no instability found up to " + at(*s.max_stable_dt) + "; " + failed +
           " (a numerical failure, not an instability)";
  if (s.no_interval)
    return "no stability interval: growth crosses " + format_number(stability_growth_threshold) +
           " per step at " + at(*s.max_stable_dt) + " and is still " +
           format_significant(*s.growth_at_half, 2) + " at half that dt";
  return "largest stable " + at(*s.max_stable_dt);
}

Stability stability(const StabilityRequest& rq, const ProgressReport& progress) {
  validate(rq);
  auto problem = make_problem(rq.problem, rq.settings);
  Stability s;
  s.solver = make_solver(rq.solver)->spec();
  s.steps = rq.steps;
  const double omega = problem->highest_frequency();
  if (std::isfinite(omega) && omega > 0) s.omega_max = omega;
  s.dt_max = s.omega_max ? 8 / omega : 1.0;
  s.criterion = "over " + std::to_string(rq.steps) + " steps: unstable when the growth per step of " +
                "|s_n - s_(n-1)|_inf (window maxima, last quarter against the second) exceeds " +
                format_number(stability_growth_threshold) + ", or the state is non-finite or |s|_inf > " +
                format_number(stability_norm_factor) + " (1 + |s0|_inf); a failed step is a numerical "
                "failure, not an instability";
  s.theory = theory_limit(rq.solver, rq.problem, rq.settings);
  Search search{s, rq, progress};
  search.largest_stable_dt();
  if (s.max_stable_dt && s.omega_max) s.omega_max_dt = *s.omega_max * *s.max_stable_dt;
  if (s.max_stable_dt && !s.limit_above_search && !s.bounded_by_failure) {
    search.report(0.5 * *s.max_stable_dt, 2);
    const StepVerdict half = stability_run(rq, 0.5 * *s.max_stable_dt);
    ++search.runs;
    search.report(0.25 * *s.max_stable_dt, 1);
    const StepVerdict quarter = stability_run(rq, 0.25 * *s.max_stable_dt);
    ++search.runs;
    if (half.verdict != RunVerdict::failed) s.growth_at_half = half.growth;
    // Growth from the method, |R| - 1 ~ c h^p with p >= 2, falls by >= 4 from h/2 to h/4;
    // growth of the motion itself (a falling rope speeding up) is a rate per unit time,
    // so per step it falls by 2 only.
    s.no_interval = s.growth_at_half && quarter.verdict != RunVerdict::failed &&
                    *s.growth_at_half > stability_growth_threshold / 100 &&
                    *s.growth_at_half > 3 * quarter.growth;
  }
  if (progress) progress(search.runs, search.runs, "");
  s.verdict = stability_verdict(s);
  return s;
}

std::string stability_json(const Stability& s) {
  JsonObject o;
  o.text("solver", s.solver).number("steps", double(s.steps)).number("max_stable_dt", s.max_stable_dt);
  o.number("omega_max_dt", s.omega_max_dt).number("omega_max", s.omega_max);
  o.number("theory_omega_max_dt", s.theory && std::isfinite(s.theory->value)
                                      ? std::optional<double>(s.theory->value) : std::nullopt);
  o.text("theory", s.theory ? (std::isinf(s.theory->value) ? "none (stable on the whole ray)"
                                                           : format_number(s.theory->value)) +
                                  " from " + s.theory->source
                            : "none known");
  o.boolean("limit_above_search", s.limit_above_search).boolean("bounded_by_failure", s.bounded_by_failure);
  o.boolean("no_interval", s.no_interval).number("growth_at_half_limit", s.growth_at_half);
  o.number("failure_dt", s.failure_dt).text("failure", s.failure);
  o.number("dt_max_searched", s.dt_max).text("criterion", s.criterion).text("verdict", s.verdict);
  return o.str();
}

}  // namespace solverlab
