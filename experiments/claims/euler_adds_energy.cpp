// euler-adds-energy — Euler's errors add energy on the conservative scenes.
// Measure: signed relative energy change (E(T) - E0)/|E0| of `euler` on harmonic
// (omega=1, dt=0.01, T=10), kepler (e=0.6, dt=1e-3, one orbit T=2 pi) and spring-pendulum
// (defaults, dt=1e-3, T=5); on harmonic also the per-step energy factor (E_N/E_0)^(1/N).
// Threshold: CONFIRMED when the change is > +1e-4 on all three scenes and the harmonic
// factor equals 1 + (omega h)^2 to 1e-9 relative; REFUTED otherwise.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {
constexpr double kGain = 1e-4, kFactorTol = 1e-9;
}  // namespace

Claim euler_adds_energy_claim() {
  Claim c;
  c.id = "euler-adds-energy";
  c.slide = "Physics, Notation, and Calculus";
  c.quote = "HINT: Euler Method is an approximation, and its errors often add energy quickly!";
  c.statement = "euler gains energy: (E(T)-E0)/|E0| > +" + num(kGain) + " on harmonic (dt=0.01, T=10), kepler "
                "(e=0.6, dt=1e-3, T=2pi) and spring-pendulum (dt=1e-3, T=5); on harmonic the "
                "per-step energy factor equals 1+(omega h)^2 to " + num(kFactorTol) + ".";
  c.experiment = "energy of one euler run per scene";
  c.expected = Verdict::confirmed;
  c.reasoning = "On x'' = -omega^2 x, Euler's step matrix [[1, h], [-omega^2 h, 1]] maps "
                "E = (v^2 + omega^2 x^2)/2 to exactly (1 + omega^2 h^2) E: every step adds energy. "
                "On any conservative oscillation the eigenvalues i omega of the Jacobian give "
                "|1 + i omega h| > 1, so the same holds to leading order (kepler, spring-pendulum).";
  c.plot = {"time t (time units)", "relative energy change (E - E0)/|E0|", false, false,
            "Energy of Euler runs against time on the three conservative scenes. Every curve "
            "rises: the errors add energy."};
  c.solvers = {"euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    struct Run { const char* problem; double dt, t_end; };
    bool all_gain = true;
    for (Run r : {Run{"harmonic", 0.01, 10}, Run{"kepler", 1e-3, 2 * M_PI}, Run{"spring-pendulum", 1e-3, 5}}) {
      auto p = make_problem(r.problem);
      const EnergySeries t = energy_series(*p, ctx.solver("euler"), r.dt, r.t_end, long(r.t_end / r.dt / 100));
      std::string name = r.problem;
      o.evidence.push_back({name.append(" energy change"), t.failed ? NAN : t.final_rel});
      all_gain = all_gain && !t.failed && t.final_rel > kGain;
      add_series(o, r.problem, t.t, t.rel);
    }
    const double h = 0.01, factor = energy_factor_per_step("harmonic", {}, ctx.solver("euler"), h, 10);
    o.evidence.push_back({"harmonic factor per step", factor});
    o.evidence.push_back({"theory 1+(omega h)^2", 1 + h * h});
    const bool exact = std::abs(factor / (1 + h * h) - 1) < kFactorTol;
    o.verdict = holds_if(all_gain && exact);
    o.detail = all_gain ? "Euler gained energy on every scene" : "Euler did not gain energy on some scene";
    return o;
  };
  return c;
}

}  // namespace solverlab
