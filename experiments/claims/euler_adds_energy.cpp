// euler-adds-energy — Euler's errors add energy on the conservative scenes.
// Range: harmonic (omega=1, T=10) at dt = 0.01, 0.05; kepler (e=0.6, one orbit T=2 pi)
// at dt = 1e-3, 2e-3; spring-pendulum (defaults, T=5) at dt = 1e-3, 2e-3: 6 cases.
// Measure per case: signed relative energy change (E(T) - E0)/|E0| of `euler`; on
// harmonic also the per-step energy factor (E_N/E_0)^(1/N).
// Case: CONFIRMED when the change is > +kGain (and on harmonic the factor equals
// 1 + (omega h)^2 to kFactorTol relative), NOT DECIDED when the run failed, REFUTED
// otherwise. The claim: the common verdict, else DEPENDS.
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
  c.statement = "euler gains energy: (E(T)-E0)/|E0| > +" + num(kGain) + " on harmonic (dt=0.01, 0.05, T=10), "
                "kepler (e=0.6, dt=1e-3, 2e-3, T=2pi) and spring-pendulum (dt=1e-3, 2e-3, T=5); on harmonic the "
                "per-step energy factor equals 1+(omega h)^2 to " + num(kFactorTol) + ".";
  c.experiment = "energy of one euler run per scene";
  c.expected = Verdict::confirmed;
  c.reasoning = "On x'' = -omega^2 x, Euler's step matrix [[1, h], [-omega^2 h, 1]] maps "
                "E = (v^2 + omega^2 x^2)/2 to exactly (1 + omega^2 h^2) E: every step adds energy. "
                "On any conservative oscillation the eigenvalues i omega of the Jacobian give "
                "|1 + i omega h| > 1, so the same holds to leading order (kepler, spring-pendulum).";
  c.plot = {"time t (time units; s on spring-pendulum)", "relative energy change (E - E0)/|E0|", false, false,
            "Energy of Euler runs against time on the three conservative scenes."};
  c.solvers = {"euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    struct Run { const char* problem; double dt, t_end; };
    for (Run r : {Run{"harmonic", 0.01, 10}, Run{"harmonic", 0.05, 10}, Run{"kepler", 1e-3, 2 * M_PI},
                  Run{"kepler", 2e-3, 2 * M_PI}, Run{"spring-pendulum", 1e-3, 5}, Run{"spring-pendulum", 2e-3, 5}}) {
      auto p = make_problem(r.problem);
      const EnergySeries t = energy_series(*p, ctx.solver("euler"), r.dt, r.t_end, long(r.t_end / r.dt / 100));
      const std::string name = std::string(r.problem) + " dt=" + num(r.dt);
      bool holds = t.final_rel > kGain;
      if (std::string(r.problem) == "harmonic") {
        const double factor = energy_factor_per_step("harmonic", {}, ctx.solver("euler"), r.dt, r.t_end);
        o.evidence.push_back({name + " factor per step / (1+(omega h)^2)", factor / (1 + r.dt * r.dt)});
        holds = holds && std::abs(factor / (1 + r.dt * r.dt) - 1) < kFactorTol;
      }
      o.cases.push_back({name, "energy change", t.failed ? NAN : t.final_rel,
                         t.failed ? Verdict::not_decided : holds_if(holds)});
      if (r.dt < 2e-3 || r.dt == 0.01) add_series(o, r.problem, t.t, t.rel);
    }
    o.verdict = combine_cases(o.cases);
    o.detail = o.verdict == Verdict::confirmed ? "Euler gained energy in every case"
                                               : "Euler did not gain energy at " + cases_with(o.cases, Verdict::refuted);
    return o;
  };
  return c;
}

}  // namespace solverlab
