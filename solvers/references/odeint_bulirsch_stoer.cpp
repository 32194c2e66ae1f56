// odeint-bulirsch-stoer -- bulirsch_stoer<State>: modified-midpoint extrapolation with
// order and step-size control (Hairer, Norsett & Wanner I, II.9), steps clipped to each
// output time. Variable order (declared 8: odeint's m_k_max is 8 columns, up to order
// 16); f-evaluations per step vary with the chosen order. Error criterion: odeint's
// default_error_checker (a_x = 1, a_dxdt = 1; docs/library-traps.md). Reconstructed after a
// bounce (its extrapolation and order history are stale).
// Source: odeint docs, "Controlled steppers" (bulirsch_stoer).
// Properties: explicit, one-step, adaptive, extrapolation (~100 f-evaluations per step).
#include "solvers/references/odeint_controlled.h"

namespace solverlab {

SolverEntry odeint_bulirsch_stoer_solver() {
  using Controlled = boost::numeric::odeint::bulirsch_stoer<State>;
  return {"odeint-bulirsch-stoer", "Boost.Odeint bulirsch_stoer, adaptive", "odeint",
          [] { return adaptive_options(); },
          [](const Parameters&) {
            return std::make_unique<odeint_glue::ControlledReference<Controlled>>(
                [](double atol, double rtol) { return Controlled(atol, rtol); });
          },
          SolverProperties{.order = 8, .extrapolation = true}};
}

}  // namespace solverlab
