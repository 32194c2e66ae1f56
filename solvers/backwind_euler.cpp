// backwind-euler — the course's 'iterative backwind' implicit method.
//   s2 = s1 + h f(t, s1)                            (forward Euler guess)
//   k times:  s3 = s2 - h f(t + h, s2)              (go back in time from s2)
//             s2 = s2 + (s1 - s3)/2                 (correct half the residue)
// The fixed point is backward Euler, s2 = s1 + h f(s2), reached only while the
// iteration contracts: for y' = lambda y the iteration map multiplies the distance to
// the fixed point by (1 + z)/2, z = h lambda, so it converges iff |1 + z| < 2. With
// R0 = 1 + z and R_{k+1} = 1/2 + (1 + z) R_k / 2:
//   k = 1: R = 1 + z + z^2/2 -- this is Heun's method, order 2;
//   k >= 2: R = 1 + z + c z^2 + ... with c != 1/2, order 1 (tending to backward Euler).
// f-evaluations per step: 1 + k. iterations=0 is forward Euler.
// Source: course notes, "Iterative Backwind Method" slides: "sErr(0) = s1 - s3(0)" and
// "Correct HALF the error: s2(1) = s2(0) + 0.5 * sErr(0)". (The later summary slide,
// "Higher-Order Implicit Methods", writes s2(1) = s2(0) - sErr/2 with the same sErr:
// a sign slip that the claims check measures; this file follows the detailed slides.)
// Option correction=summary-slide takes that summary literally, s2 = s2 - (s1 - s3)/2:
// for y' = lambda y each correction maps s2 to s2 (3 - z)/2 - s1/2, so
//   k = 1: R = 1 + z - z^2/2 (z^2 coefficient -1/2, exact 1/2): order 1 only, and
//          |R(i y)|^2 = 1 + 2 y^2 + y^4/4: on the oscillator it gains energy twice as
//          fast as forward Euler (1 + y^2);
//   the iteration multiplies the distance to backward Euler by (3 - z)/2, |.| > 1 near
//   z = 0: it is repelled from the implicit fixed point, so more corrections diverge.
// Claim backwind-summary-sign (experiments/claims/) measures it; default detailed-slides.
// Properties: explicit (a fixed number of explicit corrections), one-step; R(z) from the
// recursions above, for both corrections; a polynomial, so not A-stable. The iteration
// (FixedPointIteration) tends to backward Euler where |1 + z| < 2: on the negative real
// axis up to z = -3, on the imaginary axis up to |z| = sqrt 3.
#include <cmath>

#include "solvers/solver.h"

namespace solverlab {
namespace {

// R_k for the options: R_0 = 1 + z; detailed slides R_{j+1} = 1/2 + (1 + z) R_j / 2,
// summary slide R_{j+1} = (3 - z) R_j / 2 - 1/2.
RationalFunction stability_function(const Parameters& p) {
  const bool summary = p.get_choice("correction") == "summary-slide";
  Polynomial r{{1.0, 1.0}};
  for (long j = 0; j < p.get_integer("iterations"); ++j)
    r = summary ? Polynomial{{-0.5}} + Polynomial{{1.5, -0.5}} * r
                : Polynomial{{0.5}} + 0.5 * (Polynomial{{1.0, 1.0}} * r);
  return {r};
}

SolverProperties properties() {
  return {// Heun (order 2) after one detailed-slides correction, else first order (above).
          .order = [](const Parameters& p) {
            return p.get_integer("iterations") == 1 && p.get_choice("correction") == "detailed-slides" ? 2 : 1;
          },
          .f_evals_per_step = [](const Parameters& p) { return 1 + int(p.get_integer("iterations")); },
          .stability_function = stability_function,
          .iteration = FixedPointIteration{.option = "iterations",
                                           .limit = "backward Euler, R = 1/(1 - z) (order 1)",
                                           .contraction = "|1 + z| < 2",
                                           .real_extent = 3,
                                           .imaginary_extent = std::sqrt(3.0),
                                           .first = "Heun (order 2)"}};
}

class BackwindEuler final : public Solver {
 public:
  BackwindEuler(int iterations, bool summary_slide)
      : iterations_(iterations), sign_(summary_slide ? -1.0 : 1.0) {}
  void reset(System& sys, double, const State&, double) override {
    k_.resize(sys.dim());
    s3_.resize(sys.dim());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k_);
    s2 = s1 + h * k_;
    for (int i = 0; i < iterations_; ++i) {
      sys.f(t + h, s2, k_);
      s3_ = s2 - h * k_;
      s2 += sign_ * (s1 - s3_) / 2;
    }
    return {};
  }

 private:
  int iterations_;
  double sign_;  // +1: the detailed slides' s2 + sErr/2; -1: the summary slide's s2 - sErr/2
  State k_, s3_;
};

}  // namespace

SolverEntry backwind_euler_solver() {
  return {"backwind-euler", "course's iterative backwind Euler (k=1: Heun; k->inf: implicit Euler)",
          "hand-written",
          [] {
            Parameters p;
            p.integer("iterations", 1, 0, 1000, "backwind corrections per step");
            p.choice("correction", {"detailed-slides", "summary-slide"},
                     "s2 + (s1 - s3)/2 (detailed slides) or s2 - (s1 - s3)/2 (summary, literal)");
            return p;
          },
          [](const Parameters& p) {
            return std::make_unique<BackwindEuler>(
                int(p.get_integer("iterations")),
                p.get_choice("correction") == "summary-slide");
          },
          properties()};
}

}  // namespace solverlab
