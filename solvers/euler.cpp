// euler — forward (explicit) Euler.
//   s2 = s1 + h f(t, s1)
// Order 1. 1 f-evaluation per step. Stability function R(z) = 1 + z.
// Source: course notes, "LIST of Better-&-Better Solvers(1)", Method 1: "'Euler' or
// 'Explicit' Solver: easy, but prone to energetic errors"; RK-1 (Euler-Cauchy).
// Properties: explicit, one-step, R(z) = 1 + z (Hairer & Wanner, Solving ODEs II, IV.2);
// not A-stable, not symplectic, not symmetric (R(z) R(-z) = 1 - z^2 != 1).
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 1,
          .f_evals_per_step = 1,
          .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(1)}; },
          .state_passes = 5};  // f 2 + (s2 = s1 + h k1) 3
}

class Euler final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override { k1_.resize(sys.dim()); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k1_);
    s2 = s1 + h * k1_;
    return {};
  }

 private:
  State k1_;
};

}  // namespace

SolverEntry euler_solver() {
  return {"euler", "forward Euler, s2 = s1 + h f(s1)", "hand-written", [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<Euler>(); }, properties()};
}

}  // namespace solverlab
