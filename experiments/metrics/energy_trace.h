// Energy drift of one run: the measurement and the decision of the energy experiment
// (experiments/energy_experiment.cpp), apart so that tests/energy_experiment_test.cpp can check
// them against theory.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "support/line_fit.h"
#include "experiments/simulation.h"

namespace solverlab {

// Running statistics of a signed relative error e(t) (e.g. (E - E0)/E_scale), fed every step.
struct ErrorTrend {
  double t_half = 0;  // steps with t <= t_half are the run's first half
  double first_half_max = 0, second_half_max = 0, max_abs = 0, last = 0;
  double t_first = NAN, t_last = NAN;
  void add(double t, double e);
  double slope() const;  // least-squares slope b of e against t (1/time)
  // b (t_last - t_first): the change the fitted secular drift makes over the run.
  double secular_change() const;
  // sqrt 2 x the rms residual about the fitted line: the amplitude of a sinusoid about it.
  double oscillation() const;

 private:
  LineFit fit_;
};

// The drift class of a run:
//   failed   the run stopped early (blow-up, Newton failure): the curve ends there;
//   bounded  max |e| over the whole run <= roundoff_level, or
//            max |e| < lost_level and |secular_change| <= bounded_drift_ratio x oscillation:
//            the fitted drift moves e over the whole run by no more than its oscillation;
//   gain     otherwise, when the least-squares slope of e against t is > 0;
//   loss     otherwise (slope <= 0).
// Why a fitted drift and not the two halves' maxima: an early transient larger than
// the later values set the first half's maximum and hid AB2's linear growth on kepler (3e-3 to
// 8e-2). A linear growth has no residual about its line, so it is never bounded; a bounded
// oscillation a sin(w t) over many periods fits a slope of order a/(w T) and stays bounded.
// lost_level: an error of 10% of the energy scale is no longer a perturbation of the motion;
// a run that got there lost the invariant even if its error then stops growing (an escaped
// orbit's energy freezes, a damped rope runs out of energy to lose).
enum class Drift { gain, loss, bounded, failed };
inline constexpr double bounded_drift_ratio = 1;
inline constexpr double lost_level = 0.1;
// Round-off and solver tolerances accumulated over 10^5-10^6 steps (n eps ~ 4e-11 for 4e5
// steps): below this no drift can be told from arithmetic.
inline constexpr double roundoff_level = 1e-10;
Drift classify_drift(const ErrorTrend& trend, bool failed);
// The rule above in one sentence, from the same constants, for captions.
std::string drift_rule();
std::string drift_name(Drift d);  // "GAIN", "LOSS", "BOUNDED", "FAILED"

// One recorded point of a run: the signed relative errors at that step and their envelope
// (max |e| over the steps since the previous recorded point).
struct EnergySample {
  long step = 0;
  double t = 0;
  double energy_error = 0, energy_envelope = 0;
  double momentum_error = 0, momentum_envelope = 0;  // NaN without angular momentum
};

struct EnergyTrace {
  std::vector<EnergySample> samples;  // the last one is the run's last finite step
  ErrorTrend energy, momentum;        // over every step
  bool has_momentum = false;
  RunResult run;
};

// The step indices 1..n recorded: about `count` log-spaced, always including n.
std::vector<long> log_spaced_steps(long n, int count);

// Runs one fixed-step solver on the problem for t_end with step dt, stopping at a blow-up
// (state bound as in simulate(), relative energy error above 1e6), and records about
// `samples` points. Energies and invariants come from the problem's own energy(),
// energy_scale() and invariant("angular_momentum") (relative to |L0|).
// The energy experiment's figure group of a solver spec: "library" for the references,
// else "symplectic" when the solver's symplecticity holds for the scene's force type
// (solvers/solver.h: holds_for; velocity-dependent forces break it), else "other".
// Defined in experiments/energy_experiment.cpp.
std::string energy_group(const std::string& solver, ForceType forces);

EnergyTrace trace_energy(const Problem& problem, const std::string& solver, double dt,
                         double t_end, int samples);

}  // namespace solverlab
