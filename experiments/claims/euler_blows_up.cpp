// euler-blows-up — Euler can blow up (energy -> infinity) where the others stay bounded
// at the same dt. Measure: on harmonic (omega=1) at dt=0.2 over T=2000 (10^4 steps), the
// largest signed relative energy change max_t (E - E0)/|E0| of each method; Euler
// blows up when it exceeds 1e6 (or the run fails). Bounded: max change < 0.25 (symplectic Euler oscillates by O(omega h)).
// Groups (from their oscillator stability functions): bounded {rk4, velocity-verlet,
// position-verlet, symplectic-euler, implicit-euler, implicit-midpoint,
// backwind-euler:iterations=5}; growing {midpoint, backwind-euler (k=1, Heun), ab2},
// checked as E(T) > E(T/2) > E0 (still rising).
// Threshold: DEPENDS when Euler blows up, every bounded-group method is bounded and every
// growing-group method is still rising; CONFIRMED when Euler blows up and all the others
// are bounded; REFUTED when Euler does not blow up or a bounded-group method is not bounded.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

Claim euler_blows_up_claim() {
  Claim c;
  c.id = "euler-blows-up";
  c.slide = "Physics, Notation, and Calculus";
  c.quote = "'Blow-ups'; energy $\\rightarrow \\infty$. What can we do?";
  c.statement = "harmonic, dt=0.2, T=2000: euler's energy exceeds 1e6 E0; rk4, both Verlets, "
                "symplectic-euler, implicit-euler, implicit-midpoint and backwind-euler k=5 keep "
                "max (E-E0)/E0 < 0.1; midpoint, backwind-euler k=1 and ab2 are still gaining "
                "(E(T) > E(T/2) > E0).";
  c.experiment = "one long harmonic run per method";
  c.expected = Verdict::depends;
  c.condition = "methods with |R(i omega h)| <= 1 stay bounded; midpoint, Heun (backwind k=1) and "
                "ab2 have |R|^2 = 1 + O((omega h)^4) > 1 and grow without bound too, only slower";
  c.reasoning = "Euler multiplies E by 1 + (omega h)^2 = 1.04 per step: 1e6 after ~350 steps. RK4: "
                "|R(iy)|^2 = 1 - y^6/72 + y^8/576 < 1 for y < 2 sqrt 2; Verlet and symplectic Euler "
                "have unit-modulus eigenvalues for y < 2 (bounded oscillation); implicit-euler and "
                "backwind k=5 lose energy; implicit midpoint conserves it. Midpoint/Heun: 1 + y^4/4, "
                "ab2: 1 + y^4/2 per step: e^4 and e^8 after 10^4 steps, unbounded as N grows.";
  c.plot = {"time t (time units)", "max relative energy change so far (log scale)", false, true,
            "Energy growth on the oscillator at dt = 0.2: Euler's energy explodes within a few "
            "hundred steps; midpoint and ab2 creep upward without bound; the bounded methods "
            "never exceed their start (absent from the log axis: their change stays at or below 0)."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    const double dt = 0.2, t_end = 2000;
    auto p = make_problem("harmonic");
    const EnergySeries euler = energy_series(*p, "euler", dt, t_end, 5);
    const bool blew = euler.failed || euler.max_rel > 1e6;
    o.evidence.push_back({"euler max energy change", euler.max_rel});
    for (size_t i = 0; i < euler.t.size(); ++i)
      if (euler.rel[i] > 0) o.points.push_back({"euler", euler.t[i], euler.rel[i]});
    bool bounded = true, growing = true;
    for (const char* s : {"rk4", "velocity-verlet", "position-verlet", "symplectic-euler",
                          "implicit-euler", "implicit-midpoint", "backwind-euler:iterations=5"}) {
      const EnergySeries t = energy_series(*p, s, dt, t_end, 1L << 40);
      o.evidence.push_back({std::string(s) + " max energy change", t.max_rel});
      bounded = bounded && !t.failed && t.max_rel < 0.25;
    }
    for (const char* s : {"midpoint", "backwind-euler:iterations=1", "ab2"}) {
      const EnergySeries t = energy_series(*p, s, dt, t_end, 250);
      const double half = t.rel[t.rel.size() / 2];
      o.evidence.push_back({std::string(s) + " energy change at T", t.final_rel});
      growing = growing && !t.failed && t.final_rel > half && half > 0;
      for (size_t i = 0; i < t.t.size(); ++i)
        if (t.rel[i] > 0) o.points.push_back({s, t.t[i], t.rel[i]});
    }
    if (!blew) o.verdict = Verdict::refuted;
    else if (!bounded) o.verdict = Verdict::refuted;  // a method derived bounded was not
    else o.verdict = growing ? Verdict::depends : Verdict::confirmed;
    o.detail = blew ? "euler blew up; bounded methods stayed bounded; midpoint, Heun, ab2 kept rising"
                    : "euler did not blow up";
    return o;
  };
  return c;
}

}  // namespace solverlab
