// ab2-order — two-step Adams-Bashforth is an explicit second-order method; what does it
// do to energy? Measure: order fitted by converge() on harmonic (T=10, dt 1e-3..1e-1) and
// kepler (e=0.6, T=2 pi, dt 5e-4..2e-2); energy gain per step on harmonic at dt=0.1 over
// T=1000, as log(E_N/E_0)/N, against the theory log(1 + (omega h)^4/2).
// Threshold: CONFIRMED when both orders are in [1.8, 2.2] and the measured gain per step
// is within 10 % of theory (it gains energy, twice as fast as midpoint); REFUTED otherwise.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {
constexpr double kOrderLo = 1.8, kOrderHi = 2.2, kRateTol = 0.1;
}  // namespace

Claim ab2_order_claim() {
  Claim c;
  c.id = "ab2-order";
  c.slide = "MORE! “2-step” Adams-Bashforth:";
  c.quote = "Another (linear) Explicit Quadratic Method:";
  c.statement = "ab2's fitted order on harmonic (T=10) and kepler (e=0.6, T=2pi) in [" + num(kOrderLo) + ", " +
                num(kOrderHi) + "]; on harmonic at dt=0.1 over T=1000 it gains energy, log(E_N/E_0)/N within " +
                num(100 * kRateTol) + "% of log(1+(omega h)^4/2).";
  c.experiment = "convergence sweeps; one long energy run";
  c.expected = Verdict::confirmed;
  c.reasoning = "Local error (5/12) h^3 y''' (Hairer, Norsett & Wanner I, III.1): order 2. On "
                "y' = i omega y its principal root solves zeta^2 = zeta (1 + 3z/2) - z/2: zeta = "
                "1 + z + z^2/2 - z^3/4 - z^4/8 + ..., so |zeta(iy)|^2 = 1 + y^4/2 + O(y^6) > 1: "
                "energy gained each step, at twice midpoint's rate (1 + y^4/4).";
  c.plot = {"time t (time units)", "relative energy change (E - E0)/|E0|", false, false,
            "Energy of ab2 on the oscillator at dt = 0.1 against the theory (1 + (omega h)^4/2)^N - 1: "
            "an explicit second-order method that gains energy steadily."};
  c.solvers = {"ab2"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const OrderFit h = fitted_order("harmonic", {}, ctx.solver("ab2"), log_space(1e-3, 1e-1, 6), 10);
    const OrderFit k = fitted_order("kepler", {}, ctx.solver("ab2"), log_space(5e-4, 2e-2, 6), 2 * M_PI);
    const double dt = 0.1, t_end = 1000;
    auto p = make_problem("harmonic");
    const EnergySeries t = energy_series(*p, ctx.solver("ab2"), dt, t_end, 100);
    const double measured = std::log1p(t.final_rel) / double(t.steps);
    const double theory = std::log1p(std::pow(dt, 4) / 2);
    add_series(o, "ab2", t.t, t.rel);
    std::vector<double> th;
    for (double x : t.t) th.push_back(std::expm1(theory * std::round(x / dt)));
    add_series(o, "theory", t.t, th);
    o.evidence = {{"harmonic order", h.order}, {"kepler order", k.order},
                  {"energy gain per step", measured}, {"theory gain per step", theory}};
    const bool second = h.order >= kOrderLo && h.order <= kOrderHi && k.order >= kOrderLo && k.order <= kOrderHi;
    const bool gains = !t.failed && std::abs(measured / theory - 1) < kRateTol;
    o.verdict = holds_if(second && gains);
    o.detail = second ? (gains ? "second order; gains energy as 1 + (omega h)^4/2 per step" : "energy not as derived")
                      : "not second order";
    return o;
  };
  return c;
}

}  // namespace solverlab
