// backwind-first-iteration — in the iterative backwind method the first iteration often
// works best, and errors can grow with more iterations.
// Measure: global error at T of backwind-euler with k = 1, 2, 3, 5, 10 corrections, on
// harmonic (omega=1, dt=0.05, T=10) and kepler (e=0.6, dt=1e-3, T=2 pi).
// Threshold: CONFIRMED when on both scenes the error strictly increases with k from
// k = 1 on (k = 1 best); REFUTED otherwise.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

Claim backwind_first_iteration_claim() {
  Claim c;
  c.id = "backwind-first-iteration";
  c.slide = "Iterative Backwind Method";
  c.quote = "First iteration often works best; … Errors can GROW with excess iterations";
  c.statement = "backwind-euler's global error at T increases strictly with the corrections "
                "k = 1, 2, 3, 5, 10 on harmonic (dt=0.05, T=10) and kepler (e=0.6, dt=1e-3, T=2pi).";
  c.experiment = "backwind-euler runs with k = 1, 2, 3, 5, 10";
  c.expected = Verdict::confirmed;
  c.reasoning = "With R_0 = 1 + z and R_{k+1} = 1/2 + (1 + z) R_k/2, R_k = 1 + z + c_k z^2 + ... "
                "with c_k = 1 - 2^-k. The exact z^2 coefficient is 1/2 = c_1: k = 1 is Heun (order "
                "2); for k >= 2 the local error constant |c_k - 1/2| = 1/2 - 2^-k grows with k "
                "toward backward Euler's 1/2. The same holds for the h^2 f'f term of any f.";
  c.plot = {"backwind corrections k per step", "global error at T, max norm", true, true,
            "Global error of the iterative backwind method against its number of corrections. "
            "One correction (Heun, second order) is best; more converge to backward Euler, "
            "first order, and the error grows."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    struct Run { const char* problem; double dt, t_end; };
    bool grows = true;
    for (Run r : {Run{"harmonic", 0.05, 10}, Run{"kepler", 1e-3, 2 * M_PI}}) {
      double previous = 0;
      for (int k : {1, 2, 3, 5, 10}) {
        const double e = global_error(r.problem, {}, "backwind-euler:iterations=" + std::to_string(k),
                                      r.dt, r.t_end);
        o.evidence.push_back({std::string(r.problem) + " error k=" + std::to_string(k), e});
        o.points.push_back({r.problem, double(k), e});
        grows = grows && std::isfinite(e) && e > previous;
        previous = e;
      }
    }
    o.verdict = holds_if(grows);
    o.detail = grows ? "k=1 best; the error grows with every further correction"
                     : "the error did not grow monotonically with k";
    return o;
  };
  return c;
}

}  // namespace solverlab
