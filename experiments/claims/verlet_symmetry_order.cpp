// verlet-symmetry-order — Verlet's third-order Taylor term cancels by time symmetry, so
// it is second order. Measure: order fitted by converge() for velocity-verlet and
// position-verlet (start=extrapolate) on harmonic (T=10, dt 1e-3..1e-1) and kepler
// (e=0.6, T=2 pi, dt 5e-4..2e-2). Threshold: CONFIRMED when all four are in [1.8, 2.2].
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {
constexpr double kOrderLo = 1.8, kOrderHi = 2.2;
}  // namespace

Claim verlet_symmetry_order_claim() {
  Claim c;
  c.id = "verlet-symmetry-order";
  c.slide = "Verlet Integration: Why?";
  c.quote = "Taylor series 3rd-order term cancels (due to time-symmetry)";
  c.statement = "fitted order of velocity-verlet and position-verlet on harmonic (T=10, dt "
                "1e-3..1e-1) and kepler (e=0.6, T=2pi, dt 5e-4..2e-2) in [" + num(kOrderLo) + ", " + num(kOrderHi) + "].";
  c.experiment = "convergence sweeps";
  c.expected = Verdict::confirmed;
  c.reasoning = "q(t+h) + q(t-h) = 2 q(t) + h^2 q''(t) + (h^4/12) q''''(t) + ...: the odd terms, "
                "h^3 q''' among them, cancel, so the local error is O(h^4) and the global error "
                "O(h^2) (Hairer, Lubich & Wanner, Acta Numerica 12 (2003), 'Geometric numerical "
                "integration illustrated by the Stormer-Verlet method').";
  c.plot = {"step size dt (time units)", "global error at T, max norm", true, true,
            "Convergence of the two Verlet forms on kepler (e=0.6, one orbit), log-log. Both "
            "lines have slope 2: the third-order term cancels."};
  c.solvers = {"velocity-verlet", "position-verlet"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    struct Sweep { const char* problem; double lo, hi, t_end; };
    for (Sweep s : {Sweep{"harmonic", 1e-3, 1e-1, 10}, Sweep{"kepler", 5e-4, 2e-2, 2 * M_PI}})
      for (const char* solver : {"velocity-verlet", "position-verlet"}) {
        const OrderFit f = fitted_order(s.problem, {}, ctx.solver(solver), log_space(s.lo, s.hi, 6), s.t_end);
        o.evidence.push_back({std::string(s.problem) + " order " + solver, f.order});
        if (std::string(s.problem) == "kepler") add_series(o, solver, f.dts, f.errors);
        o.cases.push_back({std::string(s.problem) + " " + solver, "fitted order", f.order, holds_if(f.order >= kOrderLo && f.order <= kOrderHi)});
      }
    o.verdict = everywhere(o.cases);  // must hold in every case
    o.detail = o.verdict == Verdict::confirmed ? "both Verlet forms are second order" : "an order outside the window at " + cases_with(o.cases, Verdict::refuted);
    return o;
  };
  return c;
}

}  // namespace solverlab
