// velocity-verlet — the course's 'Velocity Verlet' solver (mechanical problems only).
//   q2 = q1 + h v1 + (h^2/2) a1
//   a2 = a(t + h, q2, v1 + h a1)      (velocity predicted by Euler for velocity-dependent forces)
//   v2 = v1 + (h/2)(a1 + a2)
// Order 2 (time-symmetric for position-only forces; with velocity-dependent forces the
// predicted velocity keeps it second order, unlike Boost.Odeint's, which uses v1).
// 1 acceleration evaluation per step: a2 is kept as the next step's a1 (the first step
// after a reset evaluates a1 too). R(z) does not exist in the usual sense: it is a
// partitioned method, but on x'' = -w^2 x its step matrix has |eigenvalues| = 1 for w h <= 2.
// Source: course notes, "Velocity Verlet in State Space (1)"; Swope et al., J. Chem.
// Phys. 76 (1982) 637.
// Properties: explicit, one-step; symplectic and symmetric for position-only forces (it is
// the Stormer-Verlet method: Hairer, Lubich & Wanner, GNI, VI.3 Thm 3.4, V.1); on
// x'' = -w^2 x its step matrix has determinant 1 and trace 2 - (w h)^2.
#include "solvers/solver.h"

namespace solverlab {
namespace {

SolverProperties properties() {
  return {.order = 2,
          .f_evals_per_step = 1,  // a2 is the next step's a1
          .needs_mechanical = true,
          .symplectic = true,
          .time_reversible = true,
          .oscillator_trace = {{2.0, 0.0, -1.0}},
          // acceleration 3 + q2 4 + v_predicted 3 + v2 4 half-sized arrays = 7 states
          .state_passes = 7};
}

class VelocityVerlet final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    const int n = sys.position_count();
    for (State* v : {&a1_, &a2_, &v_predicted_}) v->resize(n);
    have_a1_ = false;
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    const int n = sys.position_count();
    const auto q1 = s1.head(n), v1 = s1.tail(n);
    if (!have_a1_) sys.acceleration(t, q1, v1, a1_);
    s2.head(n) = q1 + h * v1 + (h * h / 2) * a1_;
    v_predicted_ = v1 + h * a1_;
    sys.acceleration(t + h, s2.head(n), v_predicted_, a2_);
    s2.tail(n) = v1 + (h / 2) * (a1_ + a2_);
    a1_.swap(a2_);
    have_a1_ = true;
    return {};
  }

 private:
  State a1_, a2_, v_predicted_;
  bool have_a1_ = false;
};

}  // namespace

SolverEntry velocity_verlet_solver() {
  return {"velocity-verlet", "velocity Verlet, q2 = q1 + h v1 + h^2/2 a1, v2 = v1 + h/2 (a1 + a2)",
          "hand-written", [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<VelocityVerlet>(); }, properties()};
}

}  // namespace solverlab
