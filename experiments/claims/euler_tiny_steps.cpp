// euler-tiny-steps — smaller Euler steps help only in proportion: first order.
// Measure: global error of `euler` at T=10 on harmonic (omega=1) for dt = 1e-1 ... 1e-4
// (7 log-spaced), the order fitted by converge(), and the error ratio between dt=1e-2
// and dt=1e-3 (10x the f-evaluations).
// Threshold: CONFIRMED when the fitted order is in [0.9, 1.1] and the error ratio for
// 10x the work is in [8, 12] (a tenth of the error, not a hundredth); REFUTED otherwise.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {
constexpr double kOrderLo = 0.9, kOrderHi = 1.1, kRatioLo = 8, kRatioHi = 12;
}  // namespace

Claim euler_tiny_steps_claim() {
  Claim c;
  c.id = "euler-tiny-steps";
  c.slide = "Euler + Tiny Timesteps? → Tiny Help";
  c.quote = "b) smaller errors require smaller steps";
  c.statement = "euler on harmonic, T=10, dt 1e-4..1e-1: fitted order in [" + num(kOrderLo) + ", " + num(kOrderHi) +
                "], and error(dt=1e-2)/error(dt=1e-3) in [" + num(kRatioLo) + ", " + num(kRatioHi) +
                "] for 10x the f-evaluations.";
  c.experiment = "convergence sweep of euler on harmonic";
  c.expected = Verdict::confirmed;
  c.reasoning = "Euler's local error is (h^2/2) s'' per step, so over T/h steps the global error "
                "is O(h): ten times the steps (ten times the work) buys ten times less error "
                "(Hairer, Norsett & Wanner, Solving ODEs I, II.3).";
  c.plot = {"step size dt (time units)", "global error at T=10, max norm", true, true,
            "Euler's global error on the oscillator against the step size, log-log. The slope "
            "is 1: every tenfold cut of dt (tenfold work) buys only a tenfold smaller error."};
  c.solvers = {"euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const OrderFit fit = fitted_order("harmonic", {}, ctx.solver("euler"), log_space(1e-4, 1e-1, 7), 10);
    add_series(o, "euler", fit.dts, fit.errors);
    const double ratio = global_error("harmonic", {}, ctx.solver("euler"), 1e-2, 10) /
                         global_error("harmonic", {}, ctx.solver("euler"), 1e-3, 10);
    o.evidence = {{"fitted order", fit.order}, {"error ratio for 10x work", ratio}};
    const bool first_order = fit.order >= kOrderLo && fit.order <= kOrderHi;
    o.verdict = holds_if(first_order && ratio >= kRatioLo && ratio <= kRatioHi);
    o.detail = first_order ? "first order: 10x the work for 10x less error" : "not first order";
    return o;
  };
  return c;
}

}  // namespace solverlab
