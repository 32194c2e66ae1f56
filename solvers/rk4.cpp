// rk4 — the classical ('standard') fourth-order Runge-Kutta method.
//   k1 = f(t, s1);              k2 = f(t + h/2, s1 + (h/2) k1)
//   k3 = f(t + h/2, s1 + (h/2) k2);  k4 = f(t + h, s1 + h k3)
//   s2 = s1 + (h/6)(k1 + 2 k2 + 2 k3 + k4)
// Order 4. 4 f-evaluations per step. R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24.
// Source: course notes, "New: Runge-Kutta RK-3, RK-4" (RK-4 (Quartic) or 'Standard',
// the course's k33 is k3 here); Hairer, Norsett & Wanner, Solving ODEs I, II.1.
// Properties: explicit, one-step, R(z) the quartic Taylor polynomial of e^z (Hairer &
// Wanner, Solving ODEs II, IV.2); not symmetric, not symplectic (GNI VI.4: no explicit RK is).
#include "solvers/solver.h"
#include "solvers/stage_kernels.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 4,
          .f_evals_per_step = 4,
          .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(4)}; },
          .state_passes = 25};  // 4 f 8 + fused stages 4 + 5 + 5 + (s2 += h/6 k4) 3
}

class Rk4 final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&k_, &stage_}) v->resize(sys.dim());
  }
  // s2 accumulates s1 + (h/6) k1 + (h/3) k2 + (h/3) k3 + (h/6) k4 as each k_i arrives, so one
  // buffer k_ holds k1, k2, k3, k4 in turn (solvers/stage_kernels.h).
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k_);                                        // k1
    stage_and_sum<true>(s1, k_, h / 2, h / 6, stage_, s2);
    sys.f(t + h / 2, stage_, k_);                            // k2
    stage_and_sum<false>(s1, k_, h / 2, h / 3, stage_, s2);
    sys.f(t + h / 2, stage_, k_);                            // k3
    stage_and_sum<false>(s1, k_, h, h / 3, stage_, s2);
    sys.f(t + h, stage_, k_);                                // k4
    s2 += (h / 6) * k_;
    return {};
  }

 private:
  State k_, stage_;
};

}  // namespace

SolverEntry rk4_solver() {
  return {"rk4", "classical fourth-order Runge-Kutta", "hand-written", [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<Rk4>(); }, properties()};
}

}  // namespace solverlab
