// odeint-velocity-verlet -- boost::numeric::odeint::velocity_verlet<State> on the pair
// (q, v), system acc(q, v, a, t) -> System::acceleration (mechanical problems only).
//   q2 = q1 + h v1 + h^2/2 a1;  a2 = a(t + h, q2, v1);  v2 = v1 + h/2 (a1 + a2)
// Declared order 2, not the library's order() == 1 (docs/library-traps.md); with velocity-
// dependent forces a2 uses the old velocity v1 and the method drops to first order.
// 1 acceleration evaluation per step (cached a2 reused; the first step after a reset
// evaluates a1 as well). reset() clears the cache (velocity_verlet::reset()).
// Source: odeint docs, "Symplectic solvers" (velocity_verlet); Swope et al. 1982.
// Properties: as solvers/velocity_verlet.cpp for position-only forces (Stormer-Verlet:
// symplectic, symmetric, step-matrix trace 2 - (w h)^2 on x'' = -w^2 x; GNI VI.3).
#include "solvers/references/odeint_adapter.h"

namespace solverlab {
namespace {

namespace odeint = boost::numeric::odeint;

class OdeintVelocityVerlet final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    acc_.sys = &sys;
    stepper_.reset();
    x_.first.resize(sys.position_count());
    x_.second.resize(sys.position_count());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    const int n = sys.position_count();
    acc_.sys = &sys;
    x_.first = s1.head(n);
    x_.second = s1.tail(n);
    stepper_.do_step(std::ref(acc_), x_, t, h);
    s2.head(n) = x_.first;
    s2.tail(n) = x_.second;
    return {};
  }

 private:
  odeint::velocity_verlet<State> stepper_;
  odeint_glue::Acceleration acc_;
  std::pair<State, State> x_;
};

}  // namespace

SolverEntry odeint_velocity_verlet_solver() {
  return {"odeint-velocity-verlet", "Boost.Odeint velocity_verlet (declared order 2)", "odeint",
          [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<OdeintVelocityVerlet>(); },
          SolverProperties{.order = 2,
                           .f_evals_per_step = 1,
                           .needs_mechanical = true,
                           .symplectic = true, .time_reversible = true, .oscillator_trace = {{2.0, 0.0, -1.0}},
                           .velocity_dependent_order = 1}};
}

}  // namespace solverlab
