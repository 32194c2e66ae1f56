// backwind-summary-sign — the summary slide 'Higher-Order Implicit Methods' writes the
// backwind correction as sErr = s1 - s3, s2 = s2 - sErr/2, while the detailed slides add
// (s1 - s3)/2. Claim tested: taken literally, the summary is the same method.
// Measure: backwind-euler:correction=summary-slide (k=1) against the default
// (correction=detailed-slides): order fitted by converge() on harmonic (T=10, dt
// 1e-3..1e-1) and kepler (e=0.6, T=2 pi, dt 5e-4..2e-2; first-order sweeps 250x smaller);
// harmonic's per-step energy factor at dt=0.1 against |R(i y)|^2 = 1 + 2 y^2 + y^4/4.
// Threshold: CONFIRMED (same method) when the literal version's orders are in [1.8, 2.2]
// like the default's; REFUTED when they are in [0.8, 1.2] (an erratum: the summary's sign
// must be +, or sErr = s3 - s1 as on the next slide).
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {
constexpr double kSecondLo = 1.8, kSecondHi = 2.2, kFirstLo = 0.8, kFirstHi = 1.2, kFactorTol = 1e-9;
}  // namespace

Claim backwind_summary_sign_claim() {
  Claim c;
  c.id = "backwind-summary-sign";
  c.slide = "Higher-Order Implicit Methods";
  c.quote = "Find residue: $s_{\\text{Err}} = s_1 - s_3^{(0)}$; then … Remove half-residue: "
            "$s_2^{(1)} = s_2^{(0)} - s_{\\text{Err}}/2$.";
  c.statement = "backwind-euler:correction=summary-slide is the same method as the detailed slides' "
                "(default): its fitted order on harmonic (T=10) and kepler (e=0.6, T=2pi) is in [" + num(kSecondLo) +
                ", " + num(kSecondHi) + "] like the default's (REFUTED when it is in [" + num(kFirstLo) + ", " +
                num(kFirstHi) + "] and its energy factor per step on harmonic, dt=0.1, is 1+2(omega h)^2+(omega "
                "h)^4/4 to " + num(kFactorTol) + ").";
  c.experiment = "convergence sweeps and an energy run of both corrections";
  c.expected = Verdict::refuted;
  c.erratum = "the sign of the half-residue is +: s2 = s2(0) + sErr/2, as the detailed slides have it; "
              "the summary's - makes the method first order";
  c.reasoning = "Literal: s2 <- s2 - (s1 - s3)/2 with s3 = (1 - z) s2 gives s2 (3 - z)/2 - s1/2; "
                "from s2 = 1 + z: R = 1 + z - z^2/2, whose z^2 coefficient is -1/2 instead of 1/2: "
                "order 1, not Heun's 2, and |R(iy)|^2 = (1 + y^2/2)^2 + y^2 = 1 + 2y^2 + y^4/4: it "
                "gains energy twice as fast as forward Euler (1 + y^2), against Heun's 1 + y^4/4. The correction also repels from the implicit fixed point (factor "
                "(3 - z)/2). Erratum: s2(1) = s2(0) + sErr/2 with sErr = s1 - s3(0), as the detailed "
                "slides write (or sErr = s3 - s1, as the midpoint slide does).";
  c.plot = {"step size dt (time units)", "global error at T, max norm", true, true,
            "The backwind correction as the detailed slides write it (+sErr/2) and as the "
            "summary slide writes it (-sErr/2), on kepler (e=0.6, one orbit). The literal "
            "summary converges with slope 1, not 2: a different, lower-order method."};
  c.solvers = {"backwind-euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    struct Sweep { const char* problem; double lo, hi, t_end; };
    bool literal_second = true, literal_first = true, default_second = true;
    for (Sweep s : {Sweep{"harmonic", 1e-3, 1e-1, 10}, Sweep{"kepler", 5e-4, 2e-2, 2 * M_PI}})
      for (const char* solver : {"backwind-euler", "backwind-euler:correction=summary-slide"}) {
        // First-order methods reach the asymptotic window (errors < 0.1) on kepler only at
        // smaller steps: their sweep is shifted down by a factor 250.
        const bool first = std::string(solver).find("iterations=2") != std::string::npos ||
                           std::string(solver).find("summary") != std::string::npos;
        const double shift = first && std::string(s.problem) == "kepler" ? 1.0 / 250 : 1.0;
        const OrderFit f = fitted_order(s.problem, {}, ctx.solver(solver), log_space(s.lo * shift, s.hi * shift, 6), s.t_end);
        const bool literal = std::string(solver).find("summary") != std::string::npos;
        o.evidence.push_back({std::string(s.problem) + " order " + (literal ? "summary-slide" : "detailed-slides"), f.order});
        if (std::string(s.problem) == "kepler")
          add_series(o, literal ? "summary slide as written (-sErr/2)" : "detailed slides (+sErr/2)", f.dts, f.errors);
        const bool second = f.order >= kSecondLo && f.order <= kSecondHi;
        if (literal) literal_second = literal_second && second, literal_first = literal_first && f.order >= kFirstLo && f.order <= kFirstHi;
        else default_second = default_second && second;
      }
    const double h = 0.1;
    o.evidence.push_back({"summary-slide energy factor per step",
                          energy_factor_per_step("harmonic", {}, ctx.solver("backwind-euler:correction=summary-slide"), h, 10)});
    const double factor = o.evidence.back().value, theory = 1 + 2 * h * h + std::pow(h, 4) / 4;
    o.evidence.push_back({"theory 1+2(omega h)^2+(omega h)^4/4", theory});
    o.evidence.push_back({"detailed-slides energy factor per step",
                          energy_factor_per_step("harmonic", {}, ctx.solver("backwind-euler"), h, 10)});
    if (default_second && literal_second) o.verdict = Verdict::confirmed;
    else if (default_second && literal_first && std::abs(factor / theory - 1) < kFactorTol) o.verdict = Verdict::refuted;
    else o.verdict = Verdict::depends;
    o.detail = o.verdict == Verdict::refuted
                   ? "ERRATUM: the literal summary is first order; the sign must be s2 + sErr/2"
                   : "the literal summary behaves like the detailed slides";
    return o;
  };
  return c;
}

}  // namespace solverlab
