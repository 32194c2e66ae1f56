#include "experiments/metrics/stability.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "experiments/metrics/stability_linearisation.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/json.h"

namespace solverlab {

namespace {

// g of a sequence ln|y_0|, ln|y_1|, ... over N steps (stability.h), from window maxima.
class Growth {
 public:
  explicit Growth(long steps) : n_(steps) {}
  void add(long i, double log_norm) {
    if (i == 0) first_ = log_norm;
    if (4 * i > n_ && 2 * i <= n_) early_ = std::max(early_, log_norm);
    if (4 * i > 3 * n_) late_ = std::max(late_, log_norm);
    last_step_ = i, last_ = log_norm;
  }
  long last_step() const { return last_step_; }
  double last() const { return last_; }  // ln|y| at last_step()
  double per_step() const { return (late_ - early_) / (0.5 * double(n_)); }

 private:
  static constexpr double none = -std::numeric_limits<double>::infinity();
  long n_;
  double first_ = 0, early_ = none, late_ = none, last_ = 0;
  long last_step_ = 0;
};

struct LinearGrowth {
  double excess;  // g - h alpha(J)
  double rho;     // the spectral radius of J there
  std::string failure;  // the solver failed on the frozen scene (Newton, a library error)
};

// Steps 2 and 3 of stability.h at one state of the scene. A method run that passes
// 1e200 |y_0| stops (no overflow), its g then the rate from the start, ln|y_i| / i.
LinearGrowth linear_growth(const Problem& scene, const std::string& solver_spec, double t, const State& s, double dt,
                           long n, bool always_compare, bool top_mode) {
  const Eigen::SparseMatrix<double> J = scene_jacobian(scene, t, s);
  State top;
  LinearGrowth out{0, spectral_radius(J, top_mode ? &top : nullptr), ""};
  const auto frozen = frozen_linearisation(scene, J, top_mode && top.allFinite() ? top : perturbation_start(int(J.rows())));
  auto solver = make_solver(solver_spec);
  RunOptions options;
  options.dt = dt;
  options.t_end = double(n) * dt;
  options.shorten_last_step = true;  // N dt / dt may round to N +- 1e-16
  options.blow_up_factor = 1e200;
  Growth method(n);
  const RunResult run =
      simulate(*frozen, *solver, options, [&](long i, double, const State& y) {
        if (std::isfinite(y.norm())) method.add(i, std::log(y.norm()));
      });
  if (run.failed && run.failure.rfind("blow-up", 0) != 0) {
    out.failure = run.failure;
    return out;
  }
  out.excess = run.failed ? method.last() / double(std::max(1L, method.last_step())) : method.per_step();
  if (!always_compare && !(out.excess > stability_growth_threshold)) return out;
  // No physical mode grows faster than |lambda| <= rho: beyond rho h it is the method's.
  if (!always_compare && out.excess > out.rho * dt * 1.5) return out;
  out.excess -= dt * std::max(0.0, spectral_abscissa(J));
  return out;
}

}  // namespace

StepVerdict stability_run(const StabilityRequest& rq, double dt, bool always_compare, bool top_mode) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  RunOptions options;
  options.dt = dt;
  options.t_end = double(rq.steps) * dt;
  options.shorten_last_step = true;
  // On a linear test scene J is the scene itself, so the linearisation's verdict is the run's;
  // its energy swings near a symplectic limit by 1 / (1 - (w h / 2)^2) while bounded, which a
  // runaway bound would misread. Elsewhere a run that ran away is not stable.
  if (!problem->test_eigenvalue()) {
    options.blow_up_factor = stability_norm_factor;
    if (problem->has_energy()) options.max_rel_energy_error = stability_energy_factor;
  }
  const long n = rq.steps;
  std::vector<std::pair<double, State>> states;  // (t, s) at steps 0, N/4, N/2, 3N/4, N
  State last;
  double t_last = 0;
  const long kept[] = {0, n / 4, n / 2, 3 * n / 4, n};
  const RunResult run = simulate(*problem, *solver, options, [&](long i, double t, const State& s) {
    if (std::find(std::begin(kept), std::end(kept), i) != std::end(kept)) states.push_back({t, s});
    last = s, t_last = t;
  });
  StepVerdict v;
  if (run.failed && run.failure.rfind("blow-up", 0) != 0) {
    v.verdict = RunVerdict::failed;
    v.growth = std::nan("");
    v.failure = run.failure;
    return v;
  }
  if (states.empty() || states.back().first != t_last) states.push_back({t_last, last});
  v.growth = -std::numeric_limits<double>::infinity();
  for (const auto& [t, s] : states) {
    if (!s.allFinite()) continue;
    const LinearGrowth g = linear_growth(*problem, rq.solver, t, s, dt, n, always_compare, top_mode);
    if (!g.failure.empty()) {  // the method itself failed on a linear scene: a numerical failure
      v.verdict = RunVerdict::failed;
      v.growth = std::nan("");
      v.failure = g.failure + " (on the linearisation at t=" + format_significant(t, 4) + ")";
      return v;
    }
    v.spectral_radius = std::max(v.spectral_radius, g.rho);
    if (g.excess > v.growth) {
      v.growth = g.excess;
      if (g.excess > stability_growth_threshold) {
        v.failure = "a perturbation grows by " + format_significant(g.excess, 3) +
                    " per step more than under the exact flow, on the linearisation at t=" + format_significant(t, 4);
        if (!always_compare) break;  // unstable: the other states cannot change that
      }
    }
  }
  if (v.growth > stability_growth_threshold) {
    v.verdict = RunVerdict::unstable;
  } else if (run.failed) {
    v.verdict = RunVerdict::ran_away;
    v.failure = "the run ran away (" + run.failure.substr(std::string("blow-up: ").size()) + " at t=" +
                format_significant(run.failure_time, 4) + ")";
  }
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
// to stability_precision, and the three runs (at the limit, half and a quarter of it) that
// decide whether there is an interval.
long runs_after_bracket() { return long(std::ceil(std::log2(1 / stability_precision))) + 3; }

struct Search {
  Stability& s;
  const StabilityRequest& rq;
  const ProgressReport& progress;
  long runs = 0;
  StepVerdict upper_verdict;   // the smallest dt above the limit that was not stable
  double stable_rho = 0;       // the largest rho(J) along the run at the limit

  // Before a run: the runs done and those left, this one included (an estimate until the
  // bracket is found: one more halving, then runs_after_bracket()).
  void report(double dt, long left) {
    if (progress) progress(runs, runs + left, "dt=" + format_significant(dt, 4));
  }

  // The run's verdict, keeping the smallest dt that failed numerically.
  StepVerdict run(double dt, long left) {
    report(dt, left);
    ++runs;
    const StepVerdict v = stability_run(rq, dt);
    if (v.verdict == RunVerdict::failed && (!s.failure_dt || dt < *s.failure_dt)) {
      s.failure_dt = dt;
      s.failure = v.failure;
    }
    return v;
  }

  void largest_stable_dt() {
    StepVerdict v = run(s.dt_max, 1 + 1 + runs_after_bracket());
    if (v.verdict == RunVerdict::stable) {
      s.max_stable_dt = s.dt_max;
      s.limit_above_search = true;
      stable_rho = v.spectral_radius;
      return;
    }
    double upper = s.dt_max, stable = 0;
    upper_verdict = v;
    for (int halving = 1; halving <= 30; ++halving) {
      const double dt = s.dt_max * std::ldexp(1.0, -halving);
      v = run(dt, 1 + runs_after_bracket());
      if (v.verdict == RunVerdict::stable) {
        stable = dt;
        stable_rho = v.spectral_radius;
        break;
      }
      upper = dt;
      upper_verdict = v;
    }
    if (stable == 0) return;
    while (upper - stable > stability_precision * stable) {
      const double mid = 0.5 * (stable + upper);
      const long bisections = long(std::ceil(std::log2((upper - stable) / (stability_precision * stable))));
      v = run(mid, std::max(1L, bisections) + 2);
      if (v.verdict == RunVerdict::stable) {
        stable = mid;
        stable_rho = v.spectral_radius;
      } else {
        upper = mid;
        upper_verdict = v;
      }
    }
    s.max_stable_dt = stable;
    s.bounded_by_failure = upper_verdict.verdict == RunVerdict::failed;
    s.bounded_by_runaway = upper_verdict.verdict == RunVerdict::ran_away;
    s.above = upper_verdict.failure;
  }
};

}  // namespace

std::string stability_verdict(const Stability& s) {
  if (!s.no_limit_reason.empty()) return "no limit measured: " + s.no_limit_reason;
  const auto at = [&](double dt) {
    return "dt=" + format_significant(dt, 4) +
           (s.omega_max ? " (omega_max dt=" + format_significant(*s.omega_max * dt, 4) +
                              (s.omega_max_estimated ? ", omega_max estimated as rho(J) along the run" : "") + ")"
                        : "");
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
  if (s.bounded_by_runaway)
    return "largest bounded " + at(*s.max_stable_dt) + "; above it " + s.above +
           " with no perturbation growing faster than under the exact flow: an escaped motion, not a linear instability";
  return "largest stable " + at(*s.max_stable_dt) + (s.above.empty() ? "" : "; above it " + s.above);
}

Stability stability(const StabilityRequest& rq, const ProgressReport& progress) {
  validate(rq);
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(rq.solver);
  Stability s;
  s.solver = solver->spec();
  s.steps = rq.steps;
  s.f_evals_per_step = solver->f_evals_per_step();
  s.criterion = "over " + std::to_string(rq.steps) + " steps: unstable when, at any of 5 states along the run, the "
                "solver's steps on the scene's linearisation y' = J y grow a perturbation faster than the exact flow "
                "by more than " + format_number(stability_growth_threshold) + " per step (window maxima, last quarter "
                "against the second); not stable either when the run itself ran away (|s|_inf > " +
                format_number(stability_norm_factor) + " (1 + |s0|_inf) or |E - E0| > " +
                format_number(stability_energy_factor) + " E_scale); a failed step is a numerical failure, not an "
                "instability";
  s.theory = theory_limit(rq.solver, rq.problem, rq.settings);
  const double omega = problem->highest_frequency();
  if (std::isfinite(omega) && omega > 0) {
    s.omega_max = omega;
  } else {
    const double rho0 = spectral_radius(scene_jacobian(*problem, 0, problem->initial_state()));
    if (!(rho0 > 0) || !std::isfinite(rho0)) {
      s.no_limit_reason = "the scene declares no highest frequency and its Jacobian at the initial state has spectral "
                          "radius " + format_significant(rho0, 3) + ", so there is no frequency to search dt by";
      s.verdict = stability_verdict(s);
      return s;
    }
    s.omega_max = rho0;
    s.omega_max_estimated = true;
  }
  s.dt_max = 8 / *s.omega_max;
  Search search{s, rq, progress, 0, {}, 0};
  search.largest_stable_dt();
  if (s.max_stable_dt) {
    s.spectral_radius = search.stable_rho;
    if (s.omega_max_estimated) s.omega_max = std::max(*s.omega_max, search.stable_rho);
    s.omega_max_dt = *s.omega_max * *s.max_stable_dt;
    if (s.f_evals_per_step) s.omega_max_dt_per_f_eval = *s.omega_max_dt / *s.f_evals_per_step;
  }
  if (s.max_stable_dt && !s.limit_above_search && !s.bounded_by_failure) {
    // From the top mode, over the limit run's horizon: N steps of h, 2N of h/2, 4N of h/4
    // (see stability.h).
    StabilityRequest longer = rq;
    search.report(*s.max_stable_dt, 3);
    const StepVerdict at_limit = stability_run(rq, *s.max_stable_dt, true, true);
    ++search.runs;
    longer.steps = 2 * rq.steps;
    search.report(0.5 * *s.max_stable_dt, 2);
    const StepVerdict half = stability_run(longer, 0.5 * *s.max_stable_dt, true, true);
    ++search.runs;
    longer.steps = 4 * rq.steps;
    search.report(0.25 * *s.max_stable_dt, 1);
    const StepVerdict quarter = stability_run(longer, 0.25 * *s.max_stable_dt, true, true);
    ++search.runs;
    if (half.verdict != RunVerdict::failed) s.growth_at_half = half.growth;
    s.no_interval = at_limit.verdict != RunVerdict::failed && at_limit.growth > 0.8 * stability_growth_threshold &&
                    s.growth_at_half && quarter.verdict != RunVerdict::failed &&
                    *s.growth_at_half > stability_growth_threshold / 100 &&
                    *s.growth_at_half > 3.5 * quarter.growth;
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
  o.boolean("omega_max_estimated", s.omega_max_estimated).number("jacobian_spectral_radius", s.spectral_radius);
  o.number("f_evals_per_step", s.f_evals_per_step ? std::optional<double>(*s.f_evals_per_step) : std::nullopt);
  o.number("omega_max_dt_per_f_eval", s.omega_max_dt_per_f_eval);
  o.boolean("limit_above_search", s.limit_above_search).boolean("bounded_by_failure", s.bounded_by_failure);
  o.boolean("bounded_by_runaway", s.bounded_by_runaway).text("above_limit", s.above);
  o.text("no_limit_reason", s.no_limit_reason);
  o.boolean("no_interval", s.no_interval).number("growth_at_half_limit", s.growth_at_half);
  o.number("failure_dt", s.failure_dt).text("failure", s.failure);
  o.number("dt_max_searched", s.dt_max).text("criterion", s.criterion).text("verdict", s.verdict);
  return o.str();
}

}  // namespace solverlab
