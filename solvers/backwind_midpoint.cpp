// backwind-midpoint — the course's iterative backwind method built on midpoint steps.
//   s2 = midpoint step s1 -> s2 over +h                     (forward guess)
//   k times:  s3 = midpoint step from s2 over -h           (go back in time)
//             s2 = s2 - (s3 - s1)/2                        (correct half the residue)
// Midpoint step over -h from s2: sM = s2 - (h/2) f(t + h, s2); s3 = s2 - h f(t + h/2, sM).
// The fixed point is the implicit method whose backward midpoint step lands on s1: for
// y' = lambda y, R* = 1/(1 - z + z^2/2) = e^z + O(z^3). The guess is also e^z + O(z^3),
// and each iteration multiplies the distance to R* by (1 - P(z)/2), P = 1 - z + z^2/2
// (contracts iff |1 - P/2| < 1), so every k gives order 2.
// f-evaluations per step: 2 + 2k. iterations=0 is explicit midpoint.
// Source: course notes, "Midpoint (Quadratic) Inverse Method": "Find residue: sErr =
// s3(0) - s1; Remove half-residue: s2(1) = s2(0) - sErr/2. Done!" 
// Properties: explicit (a fixed number of explicit corrections), one-step; R(z) from
// R_0 = 1 + z + z^2/2, R_{j+1} = (1 - P/2) R_j + 1/2; a polynomial, so not A-stable. The
// iteration contracts where |1 - P(z)/2| < 1: on the negative real axis up to
// z = 1 - sqrt 7, on the imaginary axis up to |z| = sqrt(2 sqrt 7 - 4).
#include <cmath>

#include "solvers/solver.h"

namespace solverlab {
namespace {

RationalFunction stability_function(const Parameters& p) {
  Polynomial r = taylor_exp(2);
  const Polynomial contraction{{0.5, 0.5, -0.25}};  // 1 - P/2, P = 1 - z + z^2/2
  for (long j = 0; j < p.get_integer("iterations"); ++j) r = contraction * r + Polynomial{{0.5}};
  return {r};
}

SolverProperties properties() {
  return {.order = 2,
          .f_evals_per_step = [](const Parameters& p) { return 2 + 2 * int(p.get_integer("iterations")); },
          .stability_function = stability_function,
          .iteration = FixedPointIteration{
              .option = "iterations",
              .limit = "the inverse of a backward midpoint step, R = 1/(1 - z + z^2/2) (order 2)",
              .contraction = "|1 - P(z)/2| < 1",
              .real_extent = std::sqrt(7.0) - 1,
              .imaginary_extent = std::sqrt(2 * std::sqrt(7.0) - 4),
              .first = ""}};
}

class BackwindMidpoint final : public Solver {
 public:
  explicit BackwindMidpoint(int iterations) : iterations_(iterations) {}
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&k1_, &k2_, &sM_, &s3_}) v->resize(sys.dim());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    midpoint(sys, t, s1, h, s2);
    for (int i = 0; i < iterations_; ++i) {
      midpoint(sys, t + h, s2, -h, s3_);
      s2 -= (s3_ - s1) / 2;
    }
    return {};
  }

 private:
  void midpoint(System& sys, double t, const State& from, double h, State& to) {
    sys.f(t, from, k1_);
    sM_ = from + (h / 2) * k1_;
    sys.f(t + h / 2, sM_, k2_);
    to = from + h * k2_;
  }
  int iterations_;
  State k1_, k2_, sM_, s3_;
};

}  // namespace

SolverEntry backwind_midpoint_solver() {
  return {"backwind-midpoint", "course's iterative backwind midpoint (order 2 for every k)",
          "hand-written",
          [] {
            Parameters p;
            p.integer("iterations", 1, 0, 1000, "backwind corrections per step");
            return p;
          },
          [](const Parameters& p) {
            return std::make_unique<BackwindMidpoint>(int(p.get_integer("iterations")));
          },
          properties()};
}

}  // namespace solverlab
