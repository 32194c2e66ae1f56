// implicit-euler — backward Euler, solved by Newton's method (solvers/newton.h, theta = 1).
//   s2 = s1 + h f(t + h, s2)
// Order 1. L-stable: R(z) = 1/(1 - z). f-evaluations per step vary: one per Newton
// iteration, plus 2 dim per Jacobian when the problem has no analytic one.
// Energy: on x'' = -w^2 x it divides the energy by exactly (1 + w^2 h^2) per step.
// Source: course notes, "REVIEW: Implicit Methods: Time-Reversals at Each Step";
// Hairer & Wanner, Solving ODEs II, IV.3.
#include "solvers/newton.h"

namespace solverlab {
namespace {

class ImplicitEuler final : public Solver {
 public:
  explicit ImplicitEuler(const Parameters& p)
      : newton_(1.0, p.get("tol"), int(p.get_integer("max_iterations"))) {}
  int order() const override { return 1; }
  int f_evals_per_step() const override { return -1; }
  void reset(System& sys, double, const State&, double) override { newton_.reset(sys); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    return newton_.solve(sys, t, s1, h, s2);
  }

 private:
  ThetaNewton newton_;
};

}  // namespace

SolverEntry implicit_euler_solver() {
  return {"implicit-euler", "backward Euler, s2 = s1 + h f(s2), by Newton", "hand-written",
          &newton_options, [](const Parameters& p) { return std::make_unique<ImplicitEuler>(p); }};
}

}  // namespace solverlab
