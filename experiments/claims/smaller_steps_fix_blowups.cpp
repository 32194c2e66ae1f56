// smaller-steps-fix-blowups — the slide's first 'hacky' remedy for Euler's blow-ups:
// "Smaller time-steps" (velocity scaling, the second: velocity-scaling-fixes-blowups).
// Range: euler on harmonic (omega = 1, x0 = 1, v0 = 0) over the fixed horizon T =
// kHorizon, kDts step sizes log-spaced from kDtHi down to kDtLo (whole steps of T).
// Measure per dt: the relative energy gain g = (E(T) - E0)/E0 and the secular trend of
// the energy (energy_drift: trend > amplitude is a steady gain; a gain below kRoundOff is
// round-off, not a gain).
// Case: REFUTED when g >= kTolerance (not fixed over T at this dt); DEPENDS when g <
// kTolerance but the energy still gains steadily (postponed, not removed); CONFIRMED when
// g < kTolerance and it does not gain. Claim: combine_cases.
// Theory: euler multiplies E by 1 + (omega h)^2 per step, so over T
//   g = (1 + (omega h)^2)^(T/h) - 1 ~ omega^2 T h:
// it falls below kTolerance once h < ln(1 + kTolerance)/(omega^2 T), but only like h (the
// work T/h grows like 1/kTolerance), and at every h the energy still grows at the rate
// ln(1 + (omega h)^2)/h ~ omega^2 h per unit time, without bound as t grows: REFUTED at
// the large steps, DEPENDS (postponed) at the small ones. Expected DEPENDS.
#include <algorithm>
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/order_check.h"
#include "support/format.h"

namespace solverlab {
namespace {

constexpr double kHorizon = 10, kTolerance = 0.05, kDtHi = 1e-1, kDtLo = 1e-4, kRoundOff = 1e-12;
constexpr int kDts = 7;
constexpr long kSamples = 200;  // energy samples per run (energy_drift reads tenths of them)

// Euler's gain over T on the oscillator (omega = 1).
double theory_gain(double h) { return std::pow(1 + h * h, kHorizon / h) - 1; }

}  // namespace

Claim smaller_steps_fix_blowups_claim() {
  Claim c;
  c.id = "smaller-steps-fix-blowups";
  c.slide = "Physics, Notation, and Calculus";
  c.quote = "Simple, 'hacky' solutions: … Smaller time-steps";
  c.statement = "euler on harmonic (omega=1, x0=1, v0=0) over T=" + num(kHorizon) + " at " + std::to_string(kDts) +
                " dt from " + num(kDtHi) + " to " + num(kDtLo) + ": a smaller step fixes the blow-up when the "
                "energy gain (E(T)-E0)/E0 is below " + num(kTolerance) + " and the energy no longer gains "
                "steadily (energy_drift trend <= amplitude, or a gain below " + num(kRoundOff) + ").";
  c.experiment = "euler runs over a fixed horizon";
  c.expected = Verdict::depends;
  c.condition = "smaller steps only postpone the blow-up: the gain over T falls below " + num(kTolerance) +
                " once dt < ln(1 + " + num(kTolerance) + ")/(omega^2 T) = " +
                format_significant(std::log1p(kTolerance) / kHorizon, 3) + ", like omega^2 T dt, but at every dt "
                "E still grows at ln(1 + (omega dt)^2)/dt per unit time";
  c.reasoning = "Euler's step matrix on x'' = -x is [[1, h], [-h, 1]], which multiplies E = (x^2 + v^2)/2 by "
                "1 + h^2 exactly: E(T)/E0 = (1 + h^2)^(T/h) = e^(T h + O(h^3)), a gain of T h + O(h^2) "
                "over T (log-log slope 1), and E(t) = E0 e^(t ln(1 + h^2)/h) is unbounded in t at every h.";
  c.plot = {"step size dt (time units)", "energy gain (E(T)-E0)/E0 (log scale)", true, true,
            "Euler's relative energy gain over T = " + num(kHorizon) + " on the oscillator against dt, beside "
            "the theory (1 + (omega dt)^2)^(T/dt) - 1 and the tolerance " + num(kTolerance) + "."};
  c.solvers = {"euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    auto p = make_problem("harmonic");
    const std::string solver = ctx.solver("euler");
    std::vector<double> dts = log_space(kDtHi, kDtLo, kDts), gains, theory, small, small_gains;
    for (double& dt : dts) dt = kHorizon / std::round(kHorizon / dt);  // whole steps of T
    long postponed = 0;
    for (double dt : dts) {
      const long steps = std::lround(kHorizon / dt);
      const EnergySeries e = energy_series(*p, solver, dt, kHorizon, std::max(1L, steps / kSamples));
      const EnergyDrift drift = energy_drift(e);
      const double gain = e.failed ? INFINITY : e.final_rel;
      const bool gaining = drift.trend > drift.amplitude && gain > kRoundOff;
      gains.push_back(gain);
      theory.push_back(theory_gain(dt));
      if (gain < kTolerance) small.push_back(dt), small_gains.push_back(gain);
      postponed += gain < kTolerance && gaining;
      o.cases.push_back({"dt=" + num(dt), "energy gain (E(T)-E0)/E0", gain,
                         gain >= kTolerance ? Verdict::refuted : gaining ? Verdict::depends : Verdict::confirmed});
      o.evidence.push_back({"dt=" + num(dt) + " energy growth rate per unit time", std::log1p(gain) / kHorizon});
    }
    add_series(o, "euler energy gain", dts, gains);
    add_series(o, "theory (1+(omega dt)**2)**(T/dt) - 1", dts, theory);
    add_series(o, "tolerance", dts, std::vector<double>(dts.size(), kTolerance));
    const double slope = small.size() >= 2 ? log_log_slope(small, small_gains) : std::nan("");
    o.evidence.push_back({"log-log slope of the gain below the tolerance", slope});
    o.verdict = combine_cases(o.cases);
    const auto [lo, hi] = std::minmax_element(gains.begin(), gains.end());
    o.detail = "energy gain over T " + format_significant(*lo, 3) + " to " + format_significant(*hi, 3) + ": below " +
               num(kTolerance) + " at " + std::to_string(small.size()) + " of " + std::to_string(dts.size()) +
               " dt (log-log slope " + format_significant(slope, 3) + " there), still gaining steadily at " +
               std::to_string(postponed) + " of those";
    return o;
  };
  return c;
}

}  // namespace solverlab
