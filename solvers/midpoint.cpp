// midpoint — explicit midpoint (RK2).
//   sM = s1 + (h/2) f(t, s1);  s2 = s1 + h f(t + h/2, sM)
// Order 2. 2 f-evaluations per step. R(z) = 1 + z + z^2/2.
// Source: course notes, "Euler -> Midpoint Method" / "You Already know Runge-Kutta 1,2":
// "Midpoint: s2 = s1 + h*sMdot where sM = s1 + (h/2)s1dot".
// Properties: explicit, one-step, R(z) = 1 + z + z^2/2, the Taylor polynomial as for every
// explicit RK method with order = stages <= 4 (Hairer & Wanner, Solving ODEs II, IV.2).
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 2,
          .f_evals_per_step = 2,
          .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(2)}; },
          .state_passes = 10};  // 2 f 4 + sM 3 + s2 3
}

class Midpoint final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    k1_.resize(sys.dim());
    k2_.resize(sys.dim());
    sM_.resize(sys.dim());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k1_);
    sM_ = s1 + (h / 2) * k1_;
    sys.f(t + h / 2, sM_, k2_);
    s2 = s1 + h * k2_;
    return {};
  }

 private:
  State k1_, k2_, sM_;
};

}  // namespace

SolverEntry midpoint_solver() {
  return {"midpoint", "explicit midpoint (RK2), s2 = s1 + h f(s1 + h/2 f(s1))", "hand-written",
          [] { return Parameters{}; }, [](const Parameters&) { return std::make_unique<Midpoint>(); }, properties()};
}

}  // namespace solverlab
