// position-verlet — the course's state-space (Stormer) Verlet (mechanical problems only).
//   q2 = 2 q1 - q0 + h^2 a1,   a1 = a(t, q1, v1)
// Order 2 with start=extrapolate (the third-order Taylor term cancels by time symmetry);
// with start=motionless, q0 = q1 is off by h v1 - (h^2/2) a1: an initial velocity error
// (q1 - q0)/h of v1 - (h/2) a1 that the method carries forever, so it is order 1 when the
// scene starts at rest (v1 = 0, as harmonic does; the declared order) and does not
// converge at all otherwise (an O(1) error). 1 acceleration per step.
// The update never reads the state's velocities: they are reported, not used.
//   Reported velocity: v2 = (q2 - q1)/h + (h/2) a2 with a2 = a(t + h, q2, (q2 - q1)/h),
//   the velocity-Verlet velocity (second order); a2 is kept as the next step's a1, so
//   reporting it costs nothing extra. For position-only forces this solver then gives
//   exactly velocity-verlet's trajectory.
// Start (the previous positions q0, which s1 does not contain), option `start`:
//   extrapolate (default): q0 = q1 - h v1 + (h^2/2) a1  ("quadratic extrapolation, backwards")
//   motionless:            q0 = q1                     ("Easy, first, 'Motionless' answer")
// After a constraint changed the state (a bounce) the solver does what the course's
// state-space Verlet does: it keeps its previous positions q0 and takes the repaired
// positions as q1, ignoring the reversed velocity (the course: "Verlet solver ignores
// all velocity values ... simple 'bouncy balls' walls still won't work").
// Source: course notes, "Verlet Integration: How (2)", "State-Space Verlet? (1)-(6)".
// Properties: explicit, two-step (q0 is history); the two-step Stormer form of Stormer-
// Verlet, equivalent to velocity Verlet (Hairer, Lubich & Wanner, GNI, I.1.4, VI.3 Thm
// 3.4): symplectic and symmetric; on x'' = -w^2 x, q2 = (2 - (w h)^2) q1 - q0.
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  // start=motionless carries an O(h) velocity error: first order from rest (the header).
  return {.order = [](const Parameters& p) { return p.get_choice("start") == "motionless" ? 1 : 2; },
          .f_evals_per_step = 1,
          .needs_mechanical = true,
          .symplectic = true,
          .time_reversible = true,
          .steps = 2,
          .oscillator_trace = {{2.0, 0.0, -1.0}},
          .one_step_twin = "velocity-verlet",
          // The update reads a velocity only as (q2 - q1)/h, first order: with forces of v
          // (damping) each step's a1 is off by O(h) and the method is first order.
          .velocity_dependent_order = 1};
}

class PositionVerlet final : public Solver {
 public:
  explicit PositionVerlet(bool motionless) : motionless_(motionless) {}

  void reset(System& sys, double t, const State& s1, double h) override {
    const int n = sys.position_count();
    for (State* v : {&q0_, &a1_, &v_difference_}) v->resize(n);
    sys.acceleration(t, s1.head(n), s1.tail(n), a1_);
    if (motionless_)
      q0_ = s1.head(n);
    else
      q0_ = s1.head(n) - h * s1.tail(n) + (h * h / 2) * a1_;
  }
  void after_constraint(System& sys, double t, const State& s1, double h) override {
    // Keep q0; only the acceleration at the repaired positions is new.
    const int n = sys.position_count();
    v_difference_ = (s1.head(n) - q0_) / h;
    sys.acceleration(t, s1.head(n), v_difference_, a1_);
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    const int n = sys.position_count();
    const auto q1 = s1.head(n);
    s2.head(n) = 2 * q1 - q0_ + (h * h) * a1_;
    q0_ = q1;
    v_difference_ = (s2.head(n) - q1) / h;
    sys.acceleration(t + h, s2.head(n), v_difference_, a1_);  // the next step's a1
    s2.tail(n) = v_difference_ + (h / 2) * a1_;
    return {};
  }

 private:
  bool motionless_;
  State q0_, a1_, v_difference_;
};

}  // namespace

SolverEntry position_verlet_solver() {
  return {"position-verlet", "course's state-space Verlet, q2 = 2 q1 - q0 + h^2 a1", "hand-written",
          [] {
            Parameters p;
            p.choice("start", {"extrapolate", "motionless"}, "how the missing q0 is made");
            return p;
          },
          [](const Parameters& p) {
            return std::make_unique<PositionVerlet>(p.get_choice("start") == "motionless");
          },
          properties()};
}

}  // namespace solverlab
