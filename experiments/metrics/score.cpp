#include "experiments/metrics/score.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <cmath>

#include "support/csv.h"
#include "support/json.h"
#include "support/line_fit.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/result_fields.h"

namespace solverlab {
namespace {

// An adaptive reference to name in a message: the first registered.
std::string first_adaptive() {
  for (const auto& e : solver_registry())
    if (make_solver(e.name)->is_adaptive()) return e.name;
  return "none";
}

}  // namespace

std::string spec_with_tolerance(const std::string& spec, std::optional<double> tol, double dt) {
  auto solver = make_solver(spec);
  if (!solver->is_adaptive()) {
    if (tol)
      throw UsageError(solver->name() + " is a fixed-step solver: give --dt H, not --tol "
                       "(--tol is for adaptive references such as " + first_adaptive() + ")");
    if (!(dt > 0)) throw UsageError(solver->name() + " is a fixed-step solver: give --dt H (the step)");
    return spec;
  }
  if (!tol) return spec;
  if (!(*tol > 0) || !std::isfinite(*tol) || *tol > 1)
    throw UsageError("--tol must be in (0, 1], got " + format_number(*tol));
  const std::string t = format_number(*tol);
  return spec + (spec.find(':') == std::string::npos ? ":" : ",") + "rtol=" + t + ",atol=" + t;
}

namespace {

// The relative error of an invariant over a run: its trend and its largest magnitude.
struct Trend {
  LineFit fit;
  double max_abs = 0, last = 0;
  void add(double t, double y) {
    fit.add(t, y);
    max_abs = std::max(max_abs, std::abs(y));
    last = y;
  }
  double slope() const { return fit.slope(); }
};

std::string params_json(const Parameters& p) {
  JsonObject o;
  for (const auto& q : p.all()) {
    if (q.choices.empty())
      o.number(q.name, q.value);
    else
      o.text(q.name, q.text());
  }
  return o.str();
}

int invariant_index(const Problem& p, const std::string& name) {
  const auto names = p.invariant_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return int(i);
  return -1;
}

}  // namespace

RunOptions blow_up_checked_run(double dt, double t_end) {
  RunOptions options;
  options.dt = dt;
  options.t_end = t_end;
  options.max_rel_energy_error = score_energy_blow_up;
  return options;
}

static RunOptions run_options(const ScoreRequest& rq) {
  RunOptions options = blow_up_checked_run(rq.dt, rq.t_end);  // adaptive: dt is the output interval
  options.max_steps = rq.max_steps;
  options.shorten_last_step = rq.shorten_last_step;
  options.last_step_option = rq.last_step_option;
  return options;
}

void validate(const ScoreRequest& rq) {
  auto problem = make_problem(rq.problem, rq.settings);
  auto solver = make_solver(spec_with_tolerance(rq.solver, rq.tol, rq.dt));
  check_fits(*solver, *problem);
  if (rq.repeat < 1) throw UsageError("--repeat must be >= 1");
  RunOptions options = run_options(rq);
  if (solver->is_adaptive()) {
    options.shorten_last_step = true;
    if (rq.dt < 0 || !std::isfinite(rq.dt)) throw UsageError("--dt must be >= 0 and finite");
    if (rq.dt == 0) {  // no output interval: only the horizon to check
      if (!(rq.t_end > 0) || !std::isfinite(rq.t_end))
        throw UsageError("--t-end must be a positive finite number, got " + format_number(rq.t_end));
      return;
    }
  }
  step_count(options);
}

Score score(const ScoreRequest& rq) {
  validate(rq);
  auto problem = make_problem(rq.problem, rq.settings);
  const std::string spec = spec_with_tolerance(rq.solver, rq.tol, rq.dt);
  auto solver = make_solver(spec);
  const RunOptions options = run_options(rq);

  Score s;
  s.problem = problem->name();
  s.params_json = params_json(problem->parameters());
  for (const auto& q : problem->parameters().all())
    s.params.emplace_back(q.name, q.choices.empty() ? format_number(q.value) : q.text());
  s.solver = solver->spec();
  s.t_end = rq.t_end;
  if (rq.tol) s.tol = rq.tol;
  if (!rq.tol || rq.dt > 0) s.dt = rq.dt;

  const State s0 = problem->initial_state();
  const bool energy = problem->has_energy();
  const double e0 = energy ? problem->energy(s0) : 0;
  const double e_scale = energy ? problem->energy_scale(s0) : 1;
  const int l_index = invariant_index(*problem, "angular_momentum");
  const double l0 = l_index >= 0 ? problem->invariant(l_index, s0) : 0;
  Trend energy_error, l_error;
  const Observer observe = [&](long, double t, const State& x) {
    if (energy) energy_error.add(t, (problem->energy(x) - e0) / e_scale);
    if (l_index >= 0) l_error.add(t, (problem->invariant(l_index, x) - l0) / std::abs(l0));
  };
  const Truth& truth = truth_at(*problem, rq.t_end);  // computed before the timing
  std::vector<double> seconds;
  auto timed_run = [&](Solver& solver_to_time) {
    const auto start = std::chrono::steady_clock::now();
    RunResult result = simulate(*problem, solver_to_time, options);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return result;
  };
  // The measuring run: a warm-up when it carries the observer, else the first timed run.
  const RunResult r = rq.trace_invariants ? simulate(*problem, *solver, options, observe) : timed_run(*solver);
  const double min_time = rq.trace_invariants ? 0 : rq.min_time;
  auto total = [&] { return std::accumulate(seconds.begin(), seconds.end(), 0.0); };
  while (int(seconds.size()) < rq.repeat && !(min_time > 0 && total() >= min_time)) {
    auto timed = make_solver(spec);
    timed_run(*timed);
  }
  s.timed_runs = int(seconds.size());
  std::sort(seconds.begin(), seconds.end());
  s.wall_seconds_min = seconds.front();
  s.wall_seconds_max = seconds.back();
  s.wall_seconds_median = seconds.size() % 2 ? seconds[seconds.size() / 2]
                                             : (seconds[seconds.size() / 2 - 1] + seconds[seconds.size() / 2]) / 2;

  s.steps = r.steps;
  s.rhs_evals = r.f_evals;
  s.jac_evals = r.jac_evals;
  s.factorisations = r.factorisations;
  s.linear_solves = r.linear_solves;
  s.linear_solve = solver->linear_solve();
  s.solver = solver->spec();  // after the run: options the scene decided (cvode-bdf's jacobian)
  s.truth = truth.kind;
  s.reference_error_bar = truth.error_bar;
  s.truth_sufficient = truth.sufficient;
  s.stable = !r.failed;
  if (r.failed) {
    s.failure = r.failure;
    s.blow_up_time = r.failure_time;
  } else {
    const State error = r.final_state - truth.state;
    s.final_error = error.lpNorm<Eigen::Infinity>();
    const int nq = problem->position_count();
    if (nq > 0) s.position_error = error.head(nq).lpNorm<Eigen::Infinity>();
    const double floor = 1e-6 * truth.state.lpNorm<Eigen::Infinity>();
    double worst = 0;
    for (int i = 0; i < error.size(); ++i)
      worst = std::max(worst, std::abs(error[i]) / std::max(std::abs(truth.state[i]), floor));
    s.scd = -std::log10(worst);
    double worst_test_set = 0;
    for (int i = 0; i < error.size(); ++i)
      worst_test_set = std::max(worst_test_set, std::abs(error[i]) / (truth.state[i] != 0 ? std::abs(truth.state[i]) : 1.0));
    s.scd_test_set = -std::log10(worst_test_set);
  }
  if (energy && rq.trace_invariants) {
    s.max_rel_energy_error = energy_error.max_abs;
    s.final_rel_energy_error = std::abs(energy_error.last);
    s.energy_drift_rate = energy_error.slope();
  }
  if (l_index >= 0 && rq.trace_invariants) s.angular_momentum_error = l_error.max_abs;
  return s;
}

namespace {

// Every score field once, in output order: the JSON object and the CSV row both come
// from this list.
constexpr auto num = field_number;

std::vector<ResultField> fields(const Score& s) {
  std::vector<ResultField> f = {{"problem", s.problem, true}};
  // JSON: one object; CSV: a column per parameter, which plotting programs and spreadsheets can read.
  f.push_back({"params", s.params_json, false, false, false, ResultField::In::json});
  for (const auto& [name, value] : s.params)
    f.push_back({"param." + name, value, false, false, false, ResultField::In::csv});
  const std::vector<ResultField> rest = {
          {"solver", s.solver, true},
          {"dt", num(s.dt)},
          {"tol", num(s.tol)},
          {"t_end", num(s.t_end)},
          {"steps", std::to_string(s.steps)},
          {"rhs_evals", std::to_string(s.rhs_evals)},
          {"jac_evals", std::to_string(s.jac_evals)},
          // null (NA) for a solver that solves no linear system
          {"linear_solve", s.linear_solve.empty() ? std::nullopt : std::optional(s.linear_solve), true},
          {"truth", s.truth, true},
          {"reference_error_bar", num(s.reference_error_bar)},
          boolean_field("truth_sufficient", s.truth_sufficient),
          {"final_error", num(s.final_error)},
          {"position_error", num(s.position_error)},
          {"scd", num(s.scd)},
          {"scd_test_set", num(s.scd_test_set)},
          {"max_rel_energy_error", num(s.max_rel_energy_error)},
          {"final_rel_energy_error", num(s.final_rel_energy_error)},
          {"energy_drift_rate", num(s.energy_drift_rate)},
          {"angular_momentum_error", num(s.angular_momentum_error)},
          boolean_field("stable", s.stable),
          {"failure", s.failure, true},
          {"blow_up_time", num(s.blow_up_time)},
          {"wall_seconds_median", num(s.wall_seconds_median)},
          {"wall_seconds_min", num(s.wall_seconds_min)},
          // added after the fields above, which keep their names and places
          {"factorisations", field_count(s.factorisations)},
          {"linear_solves", field_count(s.linear_solves)},
          {"wall_seconds_max", num(s.wall_seconds_max)}};
  f.insert(f.end(), rest.begin(), rest.end());
  return f;
}

}  // namespace

std::string score_json(const Score& s) { return fields_json(fields(s)); }
std::string score_csv_header(const Score& s) { return fields_csv_header(fields(s)); }
std::string score_csv_row(const Score& s) { return fields_csv_row(fields(s)); }

}  // namespace solverlab
