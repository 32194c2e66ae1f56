// symplectic-euler — semi-implicit (symplectic) Euler (mechanical problems only).
//   v2 = v1 + h a(t, q1, v1);   q2 = q1 + h v2
// Order 1. 1 acceleration evaluation per step. Symplectic: on x'' = -w^2 x the energy
// error stays bounded (no drift) for w h < 2.
// Source: Hairer, Lubich & Wanner, Geometric Numerical Integration, I.1.2 and VI.3.
// Properties: explicit, one-step, symplectic, not symmetric (its adjoint is the other
// semi-implicit Euler; GNI V.1, VI.3 Thm 3.3); on x'' = -w^2 x its step matrix
// [[1 - (w h)^2, h], [-w^2 h, 1]] has determinant 1 and trace 2 - (w h)^2.
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 1,
          .f_evals_per_step = 1,
          .needs_mechanical = true,
          .symplectic = true,
          .oscillator_trace = {{2.0, 0.0, -1.0}}};
}

class SymplecticEuler final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override { a_.resize(sys.position_count()); }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    const int n = sys.position_count();
    sys.acceleration(t, s1.head(n), s1.tail(n), a_);
    s2.tail(n) = s1.tail(n) + h * a_;
    s2.head(n) = s1.head(n) + h * s2.tail(n);
    return {};
  }

 private:
  State a_;
};

}  // namespace

SolverEntry symplectic_euler_solver() {
  return {"symplectic-euler", "semi-implicit Euler, v2 = v1 + h a(q1), q2 = q1 + h v2",
          "hand-written", [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<SymplecticEuler>(); }, properties()};
}

}  // namespace solverlab
