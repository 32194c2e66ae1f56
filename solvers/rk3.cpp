// rk3 — Kutta's third-order method, as written in the course.
//   k1 = f(t, s1)
//   k2 = f(t + h/2, s1 + (h/2) k1)
//   k3 = f(t + h,   s1 - h k1 + 2h k2)
//   s2 = s1 + (h/6)(k1 + 4 k2 + k3)
// Order 3. 3 f-evaluations per step. R(z) = 1 + z + z^2/2 + z^3/6.
// Source: course notes, "New: Runge-Kutta RK-3, RK-4" (RK-3 (Cubic)); Kutta (1901).
// Properties: explicit, one-step, R(z) the cubic Taylor polynomial of e^z (Hairer & Wanner,
// Solving ODEs II, IV.2: order = stages <= 4).
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 3,
          .f_evals_per_step = 3,
          .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(3)}; }};
}

class Rk3 final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&k1_, &k2_, &k3_, &stage_}) v->resize(sys.dim());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k1_);
    stage_ = s1 + (h / 2) * k1_;
    sys.f(t + h / 2, stage_, k2_);
    stage_ = s1 - h * k1_ + (2 * h) * k2_;
    sys.f(t + h, stage_, k3_);
    s2 = s1 + (h / 6) * (k1_ + 4 * k2_ + k3_);
    return {};
  }

 private:
  State k1_, k2_, k3_, stage_;
};

}  // namespace

SolverEntry rk3_solver() {
  return {"rk3", "Kutta's third-order Runge-Kutta, (k1 + 4 k2 + k3)/6", "hand-written",
          [] { return Parameters{}; }, [](const Parameters&) { return std::make_unique<Rk3>(); }, properties()};
}

}  // namespace solverlab
