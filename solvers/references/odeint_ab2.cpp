// odeint-ab2 -- boost::numeric::odeint::adams_bashforth<2, State>:
//   s2 = s1 + h (3/2 f(t, s1) - 1/2 f(t - h, s0)).  Order 2; 1 f-evaluation per step.
// The first step after every reset is one runge_kutta4 step through
//   initialize(runge_kutta4<State>(), std::ref(f), x, t, dt)   (4 f-evaluations),
// never odeint's default starter, which in 1.74 makes stepping in place first order
// (docs/library-traps.md, "Default-started adams_bashforth<2> is first order"; guarded by
// tests/reference_traps_test.cpp). The history assumes a constant h, so reset() (start,
// after a constraint, before a shortened last step) re-initialises it.
// Source: odeint docs, "Multistep methods"; Hairer, Norsett & Wanner I, III.1.
// Properties: as solvers/ab2.cpp (explicit, two-step, rho = zeta^2 - zeta, sigma = (3 zeta - 1)/2).
#include "solvers/references/odeint_adapter.h"

namespace solverlab {
namespace {

namespace odeint = boost::numeric::odeint;

class OdeintAb2 final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    f_.sys = &sys;
    stepper_.reset();
    started_ = false;
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    f_.sys = &sys;
    s2 = s1;
    if (!started_) {
      double t_start = t;  // initialize() advances x and t by one rk4 step
      stepper_.initialize(odeint::runge_kutta4<State>(), std::ref(f_), s2, t_start, h);
      started_ = true;
      return {};
    }
    stepper_.do_step(std::ref(f_), s2, t, h);
    return {};
  }

 private:
  odeint::adams_bashforth<2, State> stepper_;
  odeint_glue::Derivative f_;
  bool started_ = false;
};

}  // namespace

SolverEntry odeint_ab2_solver() {
  return {"odeint-ab2", "Boost.Odeint adams_bashforth<2>, started by runge_kutta4", "odeint",
          [] { return Parameters{}; }, [](const Parameters&) { return std::make_unique<OdeintAb2>(); },
          SolverProperties{.order = 2, .f_evals_per_step = 1, .steps = 2, .rho = {{0.0, -1.0, 1.0}}, .sigma = {{-0.5, 1.5}}}};
}

}  // namespace solverlab
