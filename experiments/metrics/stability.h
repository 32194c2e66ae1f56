// The largest stable dt of a solver on a problem (`solverlab stability`, the stability
// experiment), measured as boundedness over a fixed number of steps N, not a fixed T: a
// limit that depends on how many steps fit in a horizon is not a property of the method.
// One run at dt: N steps, with the motion per step a_n = |s_n - s_(n-1)|_inf (a constant
// offset, rope-chain's rest positions, drops out; on a linear problem a_n ~ rho^n for the
// step matrix's spectral radius rho). Its growth per step is
//   g = ln(max a_n over (3N/4, N] / max a_n over (N/4, N/2]) / (N/2),
// which is ln rho once a transient has died; window maxima rather than a fit, so that a
// bounded oscillation (a symplectic method's O(w h) energy swing, a beat near |R| = 1)
// reads g ~ 0 however large it is. The run is
//   unstable  when g > stability_growth_threshold, or the state is non-finite or exceeds
//             1e6 (1 + |s0|_inf) (a blow-up, no need to finish);
//   failed    when a step fails (a Newton solve, a library error): a numerical failure,
//             recorded with its dt and message, never counted as an instability;
//   stable    otherwise.
// Threshold: 1e-3 per step. Just 0.5 % past their limits the methods grow by ln|R| =
// 0.0037 (rk3, imaginary axis: d|R|^2/dy = sqrt 3 / 2 at y = sqrt 3), 0.0067 (ab2, real
// axis), 0.01 (euler, real axis) or more, so the measured limit sits within ~0.15 % of
// |R| = 1; below it, a linearly growing (Jordan) mode at the boundary itself reads
// ln 2 / (N/2) = 7e-4 at N = 2000, under the threshold.
// Search: from dt_max (8/omega_max when the problem knows its highest frequency, else 1)
// halve until a stable dt is found (at most 30 halvings), then bisect between it and the
// smallest dt above it that was not stable to 0.1 %. The upper end says what bounds the
// limit: growth, or a numerical failure (then no instability was found below it).
// A method with no stability interval (|R| > 1 just past z = 0: euler on harmonic) still
// has a dt where g crosses the threshold; runs at half and a quarter of the limit tell it
// apart: g at half above threshold/100, and more than 3 times g at a quarter (the method's
// |R| - 1 ~ c h^p, p >= 2, falls by >= 4; growth of the motion itself, a rate per unit
// time, by 2), means growth at every dt, and `no_interval` is set.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/metrics/stability_theory.h"
#include "support/progress.h"

namespace solverlab {

struct StabilityRequest {
  std::string problem;
  std::vector<std::string> settings;
  std::string solver;
  long steps = 2000;
};

enum class RunVerdict { stable, unstable, failed };

struct StepVerdict {
  RunVerdict verdict = RunVerdict::stable;
  double growth = 0;    // g per step; infinity for a blow-up
  std::string failure;  // the failed step's message, or the blow-up's
};

struct Stability {
  std::string solver;
  long steps = 0;
  std::optional<double> max_stable_dt;  // null when no dt searched was stable
  std::optional<double> omega_max;      // null when the problem does not know it
  std::optional<double> omega_max_dt;
  bool limit_above_search = false;  // stable even at dt_max: the true limit is larger
  bool bounded_by_failure = false;  // the dt above the limit failed numerically, not grew
  bool no_interval = false;         // growth at half the limit too (see above)
  std::optional<double> growth_at_half;  // g at max_stable_dt / 2
  std::optional<double> failure_dt;      // the smallest dt whose run failed numerically
  std::string failure;                   // its message
  std::optional<TheoryLimit> theory;     // in omega_max dt units (|z| on dahlquist)
  double dt_max = 0;
  std::string criterion;
  std::string verdict;  // one line, generated from the fields above
};

inline constexpr double stability_norm_factor = 1e6;
inline constexpr double stability_growth_threshold = 1e-3;
inline constexpr double stability_precision = 0.001;

void validate(const StabilityRequest& request);
// progress: runs done of the search's runs (the total an estimate until the limit is
// bracketed: the bisection's length follows from the bracket).
Stability stability(const StabilityRequest& request, const ProgressReport& progress = {});
std::string stability_json(const Stability& s);
// One run of request.steps steps at dt under the criterion above.
StepVerdict stability_run(const StabilityRequest& request, double dt);
// The one-line verdict: the limit, or why there is none ("newton failed at dt=...").
std::string stability_verdict(const Stability& s);

}  // namespace solverlab
