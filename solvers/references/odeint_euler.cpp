// odeint-euler -- boost::numeric::odeint::euler<State>, do_step in our own loop.
//   s2 = s1 + h f(t, s1).  Order 1, 1 f-evaluation per step (counted through System).
// Source: odeint docs, "Stepper overview" (euler); Hairer, Norsett & Wanner I, II.1.
// Traps handled (docs/library-traps.md): no integrate_const; std::ref system, counts in System.
// Properties: as solvers/euler.cpp (explicit, one-step, R(z) = 1 + z).
#include "solvers/references/odeint_adapter.h"

namespace solverlab {

SolverEntry odeint_euler_solver() {
  using Stepper = boost::numeric::odeint::euler<State>;
  return {"odeint-euler", "Boost.Odeint euler, fixed step", "odeint",
          [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<odeint_glue::Explicit<Stepper>>(); },
          SolverProperties{.order = 1,
                           .f_evals_per_step = 1,
                           .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(1)}; }}};
}

}  // namespace solverlab
