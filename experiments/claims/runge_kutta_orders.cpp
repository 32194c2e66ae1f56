// runge-kutta-orders — RK3 is third order, RK4 fourth order. Measure: order fitted by
// converge() on harmonic (T=10, dt 1e-2..2e-1) and kepler (e=0.6, T=2 pi, dt 1e-3..2e-2).
// Threshold: CONFIRMED when rk3's orders are in [2.8, 3.2] and rk4's in [3.8, 4.2].
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {
constexpr double kTol = 0.2;
}  // namespace

Claim runge_kutta_orders_claim() {
  Claim c;
  c.id = "runge-kutta-orders";
  c.slide = "New: Runge-Kutta RK-3, RK-4";
  c.quote = "RK-3 (Cubic): … RK-4 (Quartic) or 'Standard': SURPRISE! Revised k3 term!";
  c.statement = "fitted order on harmonic (T=10, dt 1e-2..2e-1) and kepler (e=0.6, T=2pi, dt "
                "1e-3..2e-2): rk3 within " + num(kTol) + " of 3, rk4 within " + num(kTol) + " of 4.";
  c.experiment = "convergence sweeps";
  c.expected = Verdict::confirmed;
  c.reasoning = "Kutta's third-order method (weights 1/6, 4/6, 1/6) and the classical RK4 satisfy "
                "the order conditions up to order 3 and 4 (Hairer, Norsett & Wanner I, II.1, "
                "Table 1.1): R(z) agrees with e^z through z^3 and z^4.";
  c.plot = {"step size dt (time units)", "global error at T, max norm", true, true,
            "Convergence of RK3 and RK4 on kepler (e=0.6, one orbit), log-log: slopes 3 and 4."};
  c.solvers = {"rk3", "rk4"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    struct Sweep { const char* problem; double lo, hi, t_end; };
    for (Sweep s : {Sweep{"harmonic", 1e-2, 2e-1, 10}, Sweep{"kepler", 1e-3, 2e-2, 2 * M_PI}})
      for (auto [solver, p] : {std::pair{"rk3", 3.0}, std::pair{"rk4", 4.0}}) {
        const OrderFit f = fitted_order(s.problem, {}, ctx.solver(solver), log_space(s.lo, s.hi, 6), s.t_end);
        o.evidence.push_back({std::string(s.problem) + " order " + solver, f.order});
        if (std::string(s.problem) == "kepler") add_series(o, solver, f.dts, f.errors);
        o.cases.push_back({std::string(s.problem) + " " + solver, "fitted order", f.order, holds_if(std::abs(f.order - p) <= kTol)});
      }
    o.verdict = everywhere(o.cases);  // must hold in every case
    o.detail = o.verdict == Verdict::confirmed ? "rk3 third order, rk4 fourth order" : "an order off by more than " + num(kTol) + " at " + cases_with(o.cases, Verdict::refuted);
    return o;
  };
  return c;
}

}  // namespace solverlab
