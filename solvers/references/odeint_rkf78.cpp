// odeint-rkf78 -- controlled runge_kutta_fehlberg78<State> (Fehlberg 7(8), NASA TR R-287,
// 1968), steps clipped to each output time. Order 8 (odeint propagates the 8th-order
// solution; error from the embedded 7th). 13 f-evaluations per attempted step (not
// FSAL). Error criterion: odeint's default_error_checker (a_x = 1, a_dxdt = 1, max norm,
// reject above 1; docs/library-traps.md). Smooth non-stiff truth: run at 1e-13.
// Source: odeint docs, "Controlled steppers".
// Properties: explicit, one-step, adaptive; the reference that stands in for the exact
// solution (experiments/metrics/truth.h), cross-checked by gsl-rk8pd, an independent
// implementation of another method.
#include "solvers/references/odeint_controlled.h"

namespace solverlab {

SolverEntry odeint_rkf78_solver() {
  namespace odeint = boost::numeric::odeint;
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>;
  return {"odeint-rkf78", "Boost.Odeint controlled runge_kutta_fehlberg78, adaptive", "odeint",
          [] { return adaptive_options(); },
          [](const Parameters&) {
            return std::make_unique<odeint_glue::ControlledReference<Controlled>>(
                [](double atol, double rtol) {
                  return odeint::make_controlled(atol, rtol, odeint::runge_kutta_fehlberg78<State>());
                });
          },
          SolverProperties{.order = 8, .truth = TruthRole::reference}};
}

}  // namespace solverlab
