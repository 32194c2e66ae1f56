// implicit-loses-energy — implicit methods lose energy, are more stable and allow larger
// steps, but are not necessarily more accurate; and does the course's iterative
// backwind method share these properties?
// Measures (harmonic, omega = 1):
//   implicit-euler: per-step energy factor at dt = 0.1 (theory 1/(1 + (omega h)^2));
//     stability at dt = 4 over stability.h's fixed number of steps (rk4, the most stable explicit method here, is
//     unstable beyond omega h = 2 sqrt 2); global error at T=10, dt=0.01 against euler's.
//   backwind-euler: energy change over T=10 at dt=0.5 with iterations k=1 and k=5; the
//     contraction factor q(omega h) of its fixed-point iteration, measured as
//     (d_20/d_10)^(1/10), d_k = |s2 after k corrections - backward Euler's s2| after one
//     step, and the omega h where q crosses 1 (bisection in [0.5, 3]).
//   the counterexamples among implicit methods: implicit-midpoint's energy change at
//     dt = 0.1 over T = 10 (it conserves quadratic invariants exactly), and
//     backwind-midpoint k=1's at dt = 0.5 over T = 10.
// Thresholds (named constants below, also printed in the statement): implicit-euler
// factor within kFactorTol of theory, stable at dt=kStableDt where rk4 is not, error >=
// kErrorRatio x euler's. Exceptions as derived: implicit-midpoint |change| < kConserved,
// backwind-euler k=1 and backwind-midpoint k=1 gain (> 0), backwind-euler k=5 loses
// (< 0), the crossing within kCrossingTol of sqrt(3). Verdict: implicit-euler's part
// failing: REFUTED; exceptions exactly as derived: DEPENDS; every implicit method losing
// (no exception): CONFIRMED; other exceptions: NOT DECIDED (the split is not the derived one).
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/stability.h"

namespace solverlab {
namespace {
constexpr double kFactorTol = 1e-9, kStableDt = 4, kErrorRatio = 0.5, kConserved = 1e-12, kCrossingTol = 0.05;
constexpr double kEnergyDt = 0.1, kBackwindDt = 0.5;
}  // namespace

Claim implicit_loses_energy_claim() {
  Claim c;
  c.id = "implicit-loses-energy";
  c.slide = "REVIEW: Implicit Methods:";
  c.quote = "errors lose energy ($E=||mv||$) due to reversed time; friction-like... … "
            "Can be FAR more stable... (but not necessarily more accurate)";
  c.statement = "harmonic: implicit-euler's energy factor per step = 1/(1+(omega h)^2) to " + num(kFactorTol) +
                " (dt=" + num(kEnergyDt) + "), it is stable at dt=" + num(kStableDt) + " over " +
                std::to_string(StabilityRequest{}.steps) + " steps where rk4 is "
                "not, and its error at T=10, dt=0.01 is >= " + num(kErrorRatio) + "x euler's. Exceptions: "
                "implicit-midpoint's |E(T)-E0|/E0 < " + num(kConserved) + " (dt=" + num(kEnergyDt) + ", T=10); at dt=" +
                num(kBackwindDt) + ", T=10 backwind-euler k=1 and backwind-midpoint k=1 gain energy, backwind-euler "
                "k=5 loses it; the backwind iteration stops converging at omega h = sqrt(3) (+-" +
                num(100 * kCrossingTol) + "%).";
  c.experiment = "energy, stability and error runs on harmonic; contraction of the backwind iteration";
  c.expected = Verdict::depends;
  c.condition = "true for implicit-euler; not for implicit-midpoint (it conserves the oscillator's "
                "energy exactly); for the iterative backwind Euler only with k >= 2 corrections (k = 1 "
                "is Heun's method and gains energy) and only while its iteration converges, omega h < "
                "sqrt(3) on the oscillator; not for backwind midpoint with k = 1 (it gains energy)";
  c.reasoning = "Backward Euler: R = 1/(1 - z), |R(i y)|^2 = 1/(1 + y^2) < 1 for every y: energy "
                "lost each step, A-stable, still first order (error constant 1/2 like Euler's). "
                "Backwind: R_0 = 1 + z, R_{k+1} = 1/2 + (1 + z) R_k/2, so the distance to backward "
                "Euler shrinks by |1 + z|/2 per correction: at z = i y that is sqrt(1 + y^2)/2 < 1 "
                "iff y < sqrt(3). R_1 = 1 + z + z^2/2 (Heun), |R_1(iy)|^2 = 1 + y^4/4 > 1; R_2 = "
                "1 + z + 3z^2/4 + z^3/4, |R_2(iy)|^2 = 1 - y^2/2 + O(y^4) < 1. Implicit midpoint: R = (1 + z/2)/(1 - "
                "z/2), |R(iy)| = 1 exactly. Backwind midpoint k = 1 (midpoint step P(z) = 1 + z + z^2/2): R = "
                "P(z) + (1 - P(z)P(-z))/2 = 1 + z + z^2/2 - z^4/8 since P(z)P(-z) = 1 + z^4/4, and "
                "|R(iy)|^2 = 1 + y^6/8 + y^8/64 > 1: a gain.";
  c.plot = {"omega h (dimensionless)", "contraction factor of one backwind correction", false, false,
            "The factor by which one more backwind correction shrinks the distance to the "
            "implicit (backward Euler) answer, measured on the oscillator, with the theory "
            "sqrt(1+(omega h)^2)/2. Above 1 (right of sqrt 3) more iterations diverge."};
  c.solvers = {"implicit-euler", "rk4", "euler", "backwind-euler", "implicit-midpoint", "backwind-midpoint"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const double h = kEnergyDt;
    const double factor = energy_factor_per_step("harmonic", {}, ctx.solver("implicit-euler"), h, 10);
    const bool loses = std::abs(factor * (1 + h * h) - 1) < kFactorTol;
    const bool ie_stable = stability_run({"harmonic", {}, ctx.solver("implicit-euler")}, kStableDt).verdict == RunVerdict::stable;
    const bool rk4_stable = stability_run({"harmonic", {}, ctx.solver("rk4")}, kStableDt).verdict == RunVerdict::stable;
    const double e_ie = global_error("harmonic", {}, ctx.solver("implicit-euler"), 0.01, 10);
    const double e_eu = global_error("harmonic", {}, ctx.solver("euler"), 0.01, 10);
    const double g1 = energy_growth("harmonic", {}, ctx.solver("backwind-euler:iterations=1"), kBackwindDt, 10);
    const double g5 = energy_growth("harmonic", {}, ctx.solver("backwind-euler:iterations=5"), kBackwindDt, 10);
    const double gm = energy_growth("harmonic", {}, ctx.solver("backwind-midpoint:iterations=1"), kBackwindDt, 10);
    const double gi = energy_growth("harmonic", {}, ctx.solver("implicit-midpoint"), h, 10);
    double lo = 0.5, hi = 3;
    for (int i = 0; i < 30; ++i) (backwind_contraction((lo + hi) / 2, ctx) < 1 ? lo : hi) = (lo + hi) / 2;
    const double crossing = (lo + hi) / 2;
    for (double y = 0.25; y <= 3.0001; y += 0.25) {
      o.points.push_back({"measured", y, backwind_contraction(y, ctx)});
      o.points.push_back({"theory sqrt(1+(omega h)^2)/2", y, std::sqrt(1 + y * y) / 2});
    }
    o.evidence = {{"implicit-euler energy factor per step", factor},
                  {"implicit-euler stable at dt=" + num(kStableDt), double(ie_stable)},
                  {"rk4 stable at dt=" + num(kStableDt), double(rk4_stable)},
                  {"implicit-euler error / euler error", e_ie / e_eu},
                  {"implicit-midpoint energy change", gi},
                  {"backwind-euler k=1 energy change", g1},
                  {"backwind-euler k=5 energy change", g5},
                  {"backwind-midpoint k=1 energy change", gm},
                  {"backwind iteration stops converging at omega h", crossing}};
    const bool implicit_ok = loses && ie_stable && !rk4_stable && e_ie >= kErrorRatio * e_eu;
    const bool as_derived = std::abs(gi) < kConserved && g1 > 0 && gm > 0 && g5 < 0 &&
                            std::abs(crossing / std::sqrt(3.0) - 1) < kCrossingTol;
    const bool all_lose = gi < -kConserved && g1 < 0 && gm < 0 && g5 < 0;
    o.verdict = !implicit_ok ? Verdict::refuted
                : as_derived ? Verdict::depends
                : all_lose   ? Verdict::confirmed
                             : Verdict::not_decided;
    o.detail = !implicit_ok ? "implicit-euler broke the statement"
               : as_derived ? "implicit-euler: all three; not implicit-midpoint (conserves), backwind k=1 "
                              "(Euler and midpoint: gain); backwind Euler only for k>=2 and omega h < sqrt 3"
               : all_lose ? "every implicit method measured lost energy"
                          : "the exceptions measured are not the derived ones";
    return o;
  };
  return c;
}

}  // namespace solverlab
