// odeint-rk4 -- boost::numeric::odeint::runge_kutta4<State> (classical RK4), do_step in
// our own loop. Order 4, exactly 4 f-evaluations per step (counted through System).
// Source: odeint docs, "Stepper overview" (runge_kutta4). Same update as solvers/rk4.cpp.
// Traps handled (docs/library-traps.md): no integrate_const; std::ref system, counts in System.
// Properties: as solvers/rk4.cpp (explicit, one-step, R(z) the quartic Taylor polynomial).
#include "solvers/references/odeint_adapter.h"

namespace solverlab {

SolverEntry odeint_rk4_solver() {
  using Stepper = boost::numeric::odeint::runge_kutta4<State>;
  return {"odeint-rk4", "Boost.Odeint runge_kutta4, fixed step", "odeint",
          [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<odeint_glue::Explicit<Stepper>>(); },
          SolverProperties{.order = 4,
                           .f_evals_per_step = 4,
                           .stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(4)}; }}};
}

}  // namespace solverlab
