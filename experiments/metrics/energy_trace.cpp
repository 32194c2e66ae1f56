// Energy drift of one run (experiments/metrics/energy_trace.h): the least-squares trend
// (support/line_fit.h) plus the per-half maxima the decision needs.
#include "experiments/metrics/energy_trace.h"

#include <algorithm>
#include <cmath>

#include "experiments/metrics/score.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {

void ErrorTrend::add(double t, double e) {
  fit_.add(t, e);
  const double a = std::abs(e);
  max_abs = std::max(max_abs, a);
  double& half = t <= t_half ? first_half_max : second_half_max;
  half = std::max(half, a);
  last = e;
  if (std::isnan(t_first)) t_first = t;
  t_last = t;
}

double ErrorTrend::slope() const { return fit_.slope(); }
double ErrorTrend::secular_change() const { return fit_.count() < 2 ? 0 : slope() * (t_last - t_first); }
double ErrorTrend::oscillation() const { return std::sqrt(2.0) * fit_.residual_rms(); }

Drift classify_drift(const ErrorTrend& trend, bool failed) {
  if (failed) return Drift::failed;
  if (trend.max_abs <= roundoff_level) return Drift::bounded;
  if (trend.max_abs < lost_level &&
      std::abs(trend.secular_change()) <= bounded_drift_ratio * trend.oscillation())
    return Drift::bounded;
  return trend.slope() > 0 ? Drift::gain : Drift::loss;
}

std::string drift_rule() {
  return "BOUNDED when the least-squares drift b of the signed error against t moves it over the "
         "run by |b| T <= " + format_number(bounded_drift_ratio) +
         " x its oscillation amplitude (sqrt 2 x the rms residual about the fitted line) and every "
         "|error| < " + format_number(lost_level) + ", or when every |error| <= " +
         format_number(roundoff_level) + " (round-off); otherwise GAIN or LOSS by the sign of b";
}

std::string drift_name(Drift d) {
  switch (d) {
    case Drift::gain: return "GAIN";
    case Drift::loss: return "LOSS";
    case Drift::bounded: return "BOUNDED";
    case Drift::failed: break;
  }
  return "FAILED";
}

std::vector<long> log_spaced_steps(long n, int count) {
  std::vector<long> steps;
  for (int j = 0; j < count; ++j) {
    const long k = std::lround(std::pow(double(n), double(j) / std::max(1, count - 1)));
    if (k >= 1 && k <= n && (steps.empty() || k > steps.back())) steps.push_back(k);
  }
  if (steps.empty() || steps.back() != n) steps.push_back(n);
  return steps;
}

EnergyTrace trace_energy(const Problem& problem, const std::string& spec, double dt, double t_end,
                         int samples) {
  auto solver = make_solver(spec);
  check_fits(*solver, problem);
  const RunOptions options = blow_up_checked_run(dt, t_end);
  const std::vector<long> steps = log_spaced_steps(step_count(options), samples);

  EnergyTrace trace;
  const State s0 = problem.initial_state();
  const double e0 = problem.energy(s0), e_scale = problem.energy_scale(s0);
  const auto names = problem.invariant_names();
  const auto found = std::find(names.begin(), names.end(), "angular_momentum");
  const int l_index = found == names.end() ? -1 : int(found - names.begin());
  const double l0 = l_index >= 0 ? problem.invariant(l_index, s0) : 0;
  trace.has_momentum = l_index >= 0;
  trace.energy.t_half = trace.momentum.t_half = t_end / 2;

  size_t next = 0;
  EnergySample current;
  current.momentum_error = current.momentum_envelope = l_index >= 0 ? 0 : NAN;
  bool recorded = true;
  const Observer observe = [&](long step, double t, const State& s) {
    const double e = (problem.energy(s) - e0) / e_scale;
    const double l = l_index >= 0 ? (problem.invariant(l_index, s) - l0) / std::abs(l0) : NAN;
    trace.energy.add(t, e);
    if (l_index >= 0) trace.momentum.add(t, l);
    if (step == 0) return;  // e = 0 by definition: nothing a log axis could show
    if (recorded) current.energy_envelope = current.momentum_envelope = 0;
    current.step = step;
    current.t = t;
    current.energy_error = e;
    current.momentum_error = l;
    current.energy_envelope = std::max(current.energy_envelope, std::abs(e));
    current.momentum_envelope = l_index >= 0 ? std::max(current.momentum_envelope, std::abs(l)) : NAN;
    recorded = next < steps.size() && step == steps[next];
    if (recorded) {
      trace.samples.push_back(current);
      ++next;
    }
  };
  trace.run = simulate(problem, *solver, options, observe);
  // A run that stopped between two points (or before its first step) still ends with one.
  if (!recorded || trace.samples.empty()) trace.samples.push_back(current);
  return trace;
}

}  // namespace solverlab
