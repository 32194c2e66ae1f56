// implicit-loses-energy — implicit methods lose energy, are more stable and allow larger
// steps, but are not necessarily more accurate; and does the course's iterative
// backwind method share these properties?
// Measures (harmonic, omega = 1):
//   implicit-euler: per-step energy factor at dt = 0.1 (theory 1/(1 + (omega h)^2));
//     stability at dt = 4 over T = 400 (rk4, the most stable explicit method here, is
//     unstable beyond omega h = 2 sqrt 2); global error at T=10, dt=0.01 against euler's.
//   backwind-euler: energy change over T=10 at dt=0.5 with iterations k=1 and k=5; the
//     contraction factor q(omega h) of its fixed-point iteration, measured as
//     (d_20/d_10)^(1/10), d_k = |s2 after k corrections - backward Euler's s2| after one
//     step, and the omega h where q crosses 1 (bisection in [0.5, 3]).
// Thresholds: implicit-euler factor within 1e-9 of theory, stable at dt=4 where rk4 is
// not, error >= 0.5x euler's (not more accurate). backwind k=1 gains (> 0), k=5 loses
// (< 0), the crossing within 5 % of sqrt(3). All of these: DEPENDS (the condition
// below); implicit-euler's part failing: REFUTED; backwind k=1 losing too: CONFIRMED.
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/stability.h"

namespace solverlab {
Claim implicit_loses_energy_claim() {
  Claim c;
  c.id = "implicit-loses-energy";
  c.slide = "REVIEW: Implicit Methods:";
  c.quote = "errors lose energy ($E=||mv||$) due to reversed time; friction-like... … "
            "Can be FAR more stable... (but not necessarily more accurate)";
  c.statement = "harmonic: implicit-euler's energy factor per step = 1/(1+(omega h)^2) (dt=0.1), it "
                "is stable at dt=4 over T=400 where rk4 is not, and its error at T=10, dt=0.01 is "
                ">= 0.5x euler's. backwind-euler (dt=0.5, T=10): k=1 gains energy, k=5 loses it; "
                "its fixed-point iteration stops converging at omega h = sqrt(3) (+-5%).";
  c.experiment = "energy, stability and error runs on harmonic; contraction of the backwind iteration";
  c.expected = Verdict::depends;
  c.condition = "true for implicit-euler; for the iterative backwind method only with k >= 2 "
                "corrections (k = 1 is Heun's method and gains energy) and only while its "
                "iteration converges, omega h < sqrt(3) on the oscillator";
  c.reasoning = "Backward Euler: R = 1/(1 - z), |R(i y)|^2 = 1/(1 + y^2) < 1 for every y: energy "
                "lost each step, A-stable, still first order (error constant 1/2 like Euler's). "
                "Backwind: R_0 = 1 + z, R_{k+1} = 1/2 + (1 + z) R_k/2, so the distance to backward "
                "Euler shrinks by |1 + z|/2 per correction: at z = i y that is sqrt(1 + y^2)/2 < 1 "
                "iff y < sqrt(3). R_1 = 1 + z + z^2/2 (Heun), |R_1(iy)|^2 = 1 + y^4/4 > 1; R_2 = "
                "1 + z + 3z^2/4 + z^3/4, |R_2(iy)|^2 = 1 - y^2/2 + O(y^4) < 1.";
  c.plot = {"omega h (dimensionless)", "contraction factor of one backwind correction", false, false,
            "The factor by which one more backwind correction shrinks the distance to the "
            "implicit (backward Euler) answer, measured on the oscillator, with the theory "
            "sqrt(1+(omega h)^2)/2. Above 1 (right of sqrt 3) more iterations diverge."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    const double h = 0.1;
    const double factor = energy_factor_per_step("harmonic", {}, "implicit-euler", h, 10);
    const bool loses = std::abs(factor * (1 + h * h) - 1) < 1e-9;
    const bool ie_stable = is_stable({"harmonic", {}, "implicit-euler", 400}, 4, 400);
    const bool rk4_stable = is_stable({"harmonic", {}, "rk4", 400}, 4, 400);
    const double e_ie = global_error("harmonic", {}, "implicit-euler", 0.01, 10);
    const double e_eu = global_error("harmonic", {}, "euler", 0.01, 10);
    const double g1 = energy_growth("harmonic", {}, "backwind-euler:iterations=1", 0.5, 10);
    const double g5 = energy_growth("harmonic", {}, "backwind-euler:iterations=5", 0.5, 10);
    double lo = 0.5, hi = 3;
    for (int i = 0; i < 30; ++i) (backwind_contraction((lo + hi) / 2) < 1 ? lo : hi) = (lo + hi) / 2;
    const double crossing = (lo + hi) / 2;
    for (double y = 0.25; y <= 3.0001; y += 0.25) {
      o.points.push_back({"measured", y, backwind_contraction(y)});
      o.points.push_back({"theory sqrt(1+(omega h)^2)/2", y, std::sqrt(1 + y * y) / 2});
    }
    o.evidence = {{"implicit-euler energy factor per step", factor},
                  {"implicit-euler stable at dt=4", double(ie_stable)},
                  {"rk4 stable at dt=4", double(rk4_stable)},
                  {"implicit-euler error / euler error", e_ie / e_eu},
                  {"backwind k=1 energy change", g1},
                  {"backwind k=5 energy change", g5},
                  {"backwind iteration stops converging at omega h", crossing}};
    const bool implicit_ok = loses && ie_stable && !rk4_stable && e_ie >= 0.5 * e_eu;
    const bool backwind_split = g1 > 0 && g5 < 0 && std::abs(crossing / std::sqrt(3.0) - 1) < 0.05;
    if (!implicit_ok) o.verdict = Verdict::refuted;
    else if (backwind_split) o.verdict = Verdict::depends;
    else o.verdict = g1 < 0 ? Verdict::confirmed : Verdict::refuted;
    o.detail = implicit_ok ? (backwind_split ? "implicit-euler: all three; backwind: only k>=2 and omega h < sqrt 3"
                                             : "backwind does not split as derived")
                           : "implicit-euler broke the statement";
    return o;
  };
  return c;
}

}  // namespace solverlab
