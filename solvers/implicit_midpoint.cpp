// implicit-midpoint — the implicit midpoint rule, by Newton (solvers/newton.h, theta = 1/2).
//   s2 = s1 + h f(t + h/2, (s1 + s2)/2)
// Order 2. A-stable and symplectic; conserves quadratic invariants exactly (the harmonic
// oscillator's energy), R(z) = (1 + z/2)/(1 - z/2). f-evaluations per step vary (Newton).
// Source: Hairer, Lubich & Wanner, Geometric Numerical Integration, I.1.2 and IV.2.
// Properties: implicit, one-step, symplectic (GNI VI.4 Thm 4.2: Gauss collocation),
// symmetric (GNI V.1; for every f, velocity-dependent forces too), A-stable (|R| <= 1 for Re z <= 0, = 1 on the imaginary axis).
#include "solvers/newton.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 2,
          .iterates_to_convergence = true,
          .implicit = true,
          .symplectic = true,
          .time_reversible = true,
          .a_stable = true,
          .stability_function = [](const Parameters&) { return RationalFunction{{{1.0, 0.5}}, {{1.0, -0.5}}}; },
          // A symmetric Runge-Kutta method is symmetric for every f (GNI V.2, Thm 2.3),
          // damping and Coriolis forces included.
          .time_reversible_for = {ForceType::position_only, ForceType::velocity_dependent, ForceType::time_dependent}};
}

}  // namespace

SolverEntry implicit_midpoint_solver() {
  return {"implicit-midpoint", "implicit midpoint, s2 = s1 + h f((s1 + s2)/2), by Newton",
          "hand-written", &newton_options,
          [](const Parameters& p) { return std::make_unique<ThetaMethod>(0.5, p); },
          properties()};
}

}  // namespace solverlab
