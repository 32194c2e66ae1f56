// backwind-midpoint-order — the backwind midpoint method is a 'higher-order' implicit
// method. Measure: fitted order (converge()) on harmonic (T=10, dt 1e-3..1e-1) and kepler
// (e=0.6, T=2 pi, dt 5e-4..2e-2) of backwind-midpoint (k=1), backwind-euler with k=2
// (the course's implicit method it improves on) and midpoint (its explicit base); and the
// largest stable dt on harmonic (stability(), T=100) of backwind-midpoint and implicit-euler.
// Threshold: DEPENDS (as expected) when backwind-midpoint's order is in [1.8, 2.2] on both
// scenes while backwind-euler k=2's is in [0.8, 1.2] and midpoint's in [1.8, 2.2]:
// higher than backwind Euler, not higher than midpoint. CONFIRMED when its order > 2.5;
// REFUTED when it is not above backwind-euler k=2's. Stability is reported, not thresholded.
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/stability.h"

namespace solverlab {

Claim backwind_midpoint_order_claim() {
  Claim c;
  c.id = "backwind-midpoint-order";
  c.slide = "Midpoint (Quadratic) Inverse Method";
  c.quote = "Try this higher-order implicit or ‘backwind’ method:";
  c.statement = "fitted order on harmonic (T=10) and kepler (e=0.6, T=2pi): backwind-midpoint "
                "in [1.8, 2.2], backwind-euler:iterations=2 in [0.8, 1.2], midpoint in [1.8, 2.2]; "
                "largest stable dt on harmonic (T=100) reported.";
  c.experiment = "convergence sweeps; stability search";
  c.expected = Verdict::depends;
  c.condition = "higher order than the iterative backwind Euler with k >= 2 (order 1), but the "
                "same order 2 as explicit midpoint and as backwind Euler with k = 1 (Heun)";
  c.reasoning = "solvers/backwind_midpoint.cpp: the guess is e^z + O(z^3), the fixed point "
                "R* = 1/(1 - z + z^2/2) = e^z + O(z^3), and each correction moves the guess "
                "toward R* by a factor (1 - P(z)/2): every k keeps order 2, never 3.";
  c.plot = {"step size dt (time units)", "global error at T, max norm", true, true,
            "Convergence of the backwind midpoint method against its explicit base (midpoint) "
            "and the iterative backwind Euler with two corrections, on kepler (e=0.6, one "
            "orbit). Backwind midpoint's slope is 2, like midpoint's: higher than backwind "
            "Euler's 1, not higher than midpoint."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    struct Sweep { const char* problem; double lo, hi, t_end; };
    auto in = [](double x, double a, double b) { return x >= a && x <= b; };
    bool second = true, be_first = true, mid_second = true;
    double max_order = 0;
    for (Sweep s : {Sweep{"harmonic", 1e-3, 1e-1, 10}, Sweep{"kepler", 5e-4, 2e-2, 2 * M_PI}}) {
      for (const char* solver : {"backwind-midpoint", "backwind-euler:iterations=2", "midpoint"}) {
        // First-order methods reach the asymptotic window (errors < 0.1) on kepler only at
        // smaller steps: their sweep is shifted down by a factor 250.
        const bool first = std::string(solver).find("iterations=2") != std::string::npos ||
                           std::string(solver).find("summary") != std::string::npos;
        const double shift = first && std::string(s.problem) == "kepler" ? 1.0 / 250 : 1.0;
        const OrderFit f = fitted_order(s.problem, {}, solver, log_space(s.lo * shift, s.hi * shift, 6), s.t_end);
        o.evidence.push_back({std::string(s.problem) + " order " + solver, f.order});
        if (std::string(s.problem) == "kepler") add_series(o, solver, f.dts, f.errors);
        const std::string name = solver;
        if (name == "backwind-midpoint") second = second && in(f.order, 1.8, 2.2), max_order = std::max(max_order, f.order);
        if (name == "midpoint") mid_second = mid_second && in(f.order, 1.8, 2.2);
        if (name == "backwind-euler:iterations=2") be_first = be_first && in(f.order, 0.8, 1.2);
      }
    }
    for (const char* solver : {"backwind-midpoint", "implicit-euler"}) {
      const Stability st = stability({"harmonic", {}, solver, 100});
      o.evidence.push_back({std::string("harmonic max stable dt ") + solver,
                            st.max_stable_dt ? *st.max_stable_dt : NAN});
    }
    if (second && be_first && mid_second) o.verdict = Verdict::depends;
    else if (max_order > 2.5) o.verdict = Verdict::confirmed;
    else o.verdict = Verdict::refuted;
    o.detail = o.verdict == Verdict::depends ? "order 2: above backwind Euler k>=2, equal to midpoint"
                                             : "orders not as derived";
    return o;
  };
  return c;
}

}  // namespace solverlab
