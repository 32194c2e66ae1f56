// ab2 — two-step Adams-Bashforth (explicit).
//   s2 = s1 + (3/2) h f(t, s1) - (h/2) f(t - h, s0)
// Order 2. 1 f-evaluation per step once started; the first step (and the first after a
// constraint changed the state) is one midpoint step (option start=midpoint, 2
// f-evaluations) or one Euler step (start=euler, 1 f-evaluation: its O(h^2) local error
// is made once, so the global order stays 2, with a larger constant).
// It keeps f(s0) as history and assumes a constant h.
// Source: course notes, 'MORE! "2-step" Adams-Bashforth': "s2 = s1 + (3/2)h*s1dot -
// (h/2)*s0dot"; Hairer, Norsett & Wanner, Solving ODEs I, III.1.
// Properties: explicit, two-step, linear multistep with rho(zeta) = zeta^2 - zeta and
// sigma(zeta) = (3 zeta - 1)/2 (Hairer, Norsett & Wanner I, III.1-3): no stability
// interval on the imaginary axis.
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 2,
          .f_evals_per_step = 1,  // the first step: 2 (start=midpoint) or 1 (start=euler)
          .steps = 2,
          .rho = {{0.0, -1.0, 1.0}},
          .sigma = {{-0.5, 1.5}},
          .state_passes = 6};  // f 2 + (s1, f1, f0 -> s2) 4
}

class Ab2 final : public Solver {
 public:
  explicit Ab2(bool euler_start) : euler_start_(euler_start) {}
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&f0_, &f1_, &sM_}) v->resize(sys.dim());
    started_ = false;
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, f1_);
    if (!started_) {
      if (euler_start_) {
        s2 = s1 + h * f1_;
      } else {
        sM_ = s1 + (h / 2) * f1_;
        sys.f(t + h / 2, sM_, f0_);  // f0_ is free until the history starts
        s2 = s1 + h * f0_;
      }
      started_ = true;
    } else {
      s2 = s1 + (1.5 * h) * f1_ - (0.5 * h) * f0_;
    }
    f0_.swap(f1_);  // this step's f(s1) is the next step's f(s0)
    return {};
  }

 private:
  bool euler_start_;
  bool started_ = false;
  State f0_, f1_, sM_;
};

}  // namespace

SolverEntry ab2_solver() {
  return {"ab2", "two-step Adams-Bashforth, s2 = s1 + 3h/2 f(s1) - h/2 f(s0)", "hand-written",
          [] {
            Parameters p;
            p.choice("start", {"midpoint", "euler"}, "the one-step method of the first step");
            return p;
          },
          [](const Parameters& p) { return std::make_unique<Ab2>(p.get_choice("start") == "euler"); },
          properties()};
}

}  // namespace solverlab
