// implicit-midpoint — the implicit midpoint rule, by Newton (solvers/newton.h, theta = 1/2).
//   s2 = s1 + h f(t + h/2, (s1 + s2)/2)
// Order 2. A-stable and symplectic; conserves quadratic invariants exactly (the harmonic
// oscillator's energy), R(z) = (1 + z/2)/(1 - z/2). f-evaluations per step vary (Newton).
// Source: Hairer, Lubich & Wanner, Geometric Numerical Integration, I.1.2 and IV.2.
#include "solvers/newton.h"

namespace solverlab {
namespace {

class ImplicitMidpoint final : public Solver {
 public:
  explicit ImplicitMidpoint(const Parameters& p)
      : newton_(0.5, p.get("tol"), int(p.get_integer("max_iterations"))) {}
  int order() const override { return 2; }
  int f_evals_per_step() const override { return -1; }
  void reset(System& sys, double, const State&, double) override { newton_.reset(sys); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    return newton_.solve(sys, t, s1, h, s2);
  }

 private:
  ThetaNewton newton_;
};

}  // namespace

SolverEntry implicit_midpoint_solver() {
  return {"implicit-midpoint", "implicit midpoint, s2 = s1 + h f((s1 + s2)/2), by Newton",
          "hand-written", &newton_options,
          [](const Parameters& p) { return std::make_unique<ImplicitMidpoint>(p); }};
}

}  // namespace solverlab
