// implicit-euler — backward Euler, solved by Newton's method (solvers/newton.h, theta = 1).
//   s2 = s1 + h f(t + h, s2)
// Order 1. L-stable: R(z) = 1/(1 - z). f-evaluations per step vary: one per Newton
// iteration, plus 2 dim per Jacobian when the problem has no analytic one.
// Energy: on x'' = -w^2 x it divides the energy by exactly (1 + w^2 h^2) per step.
// Source: course notes, "REVIEW: Implicit Methods: Time-Reversals at Each Step";
// Hairer & Wanner, Solving ODEs II, IV.3.
// Properties: implicit, one-step, A-stable (|1/(1 - z)| <= 1 for Re z <= 0, HW II IV.3);
// not symplectic, not symmetric (its adjoint is forward Euler).
#include "solvers/newton.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 1,
          .iterates_to_convergence = true,
          .implicit = true,
          .a_stable = true,
          .stability_function = [](const Parameters&) { return RationalFunction{{{1.0}}, {{1.0, -1.0}}}; }};
}

}  // namespace

SolverEntry implicit_euler_solver() {
  return {"implicit-euler", "backward Euler, s2 = s1 + h f(s2), by Newton", "hand-written",
          &newton_options, [](const Parameters& p) { return std::make_unique<ThetaMethod>(1.0, p); },
          properties()};
}

}  // namespace solverlab
