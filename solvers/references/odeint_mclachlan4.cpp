// odeint-mclachlan4 -- boost::numeric::odeint::symplectic_rkn_sb3a_mclachlan<State>,
// McLachlan's 6-stage symmetric composition (SIAM J. Sci. Comput. 16 (1995) 151) on
// the pair (q, p) with p = v (unit mass) and a force function of q only.
// Order 4, 6 acceleration evaluations per step (one per stage, counted through System).
// Traps handled (docs/library-traps.md): symplectic steppers assume an autonomous system with
// position-only forces: problems with forces_depend_on_velocity() are refused
// (check_fits and step), and the force function gets no time. So time rides along as one
// more coordinate, q[n] = t with momentum p[n] = 1 and force 0: the stepper's own drifts
// q += a_l h p then carry it to each stage's time t + (a_1 + ... + a_l) h, which is the
// force's time (forced-oscillator; evaluating at the step's start t would make it first
// order there). The force is evaluated with v = 0. No state is kept between steps.
// Source: odeint docs, "Symplectic solvers".
// Properties: explicit, one-step; a symmetric composition of symplectic Euler-type
// stages, so symplectic and symmetric (McLachlan 1995; GNI V.3, VI.4). Its step-matrix
// trace on the oscillator is not declared (no stability overlay).
#include "solvers/references/odeint_adapter.h"

namespace solverlab {
namespace {

namespace odeint = boost::numeric::odeint;

// dp/dt = a(t, q), the form odeint's single-function symplectic system takes, on q and p
// extended by the time coordinate (last component).
struct Force {
  System* sys = nullptr;
  const State* zero = nullptr;
  void operator()(const State& q, State& dpdt) const {
    const Eigen::Index n = q.size() - 1;
    sys->acceleration(q[n], q.head(n), *zero, dpdt.head(n));
    dpdt[n] = 0;
  }
};

class OdeintMcLachlan4 final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    const int n = sys.position_count();
    x_.first.resize(n + 1);
    x_.second.resize(n + 1);
    zero_ = State::Zero(n);
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    if (sys.problem().forces_depend_on_velocity())
      return StepResult::fail(name() + " needs position-only forces; " + sys.problem().name() +
                              " has velocity-dependent ones");
    const int n = sys.position_count();
    force_ = {&sys, &zero_};
    x_.first.head(n) = s1.head(n);
    x_.first[n] = t;
    x_.second.head(n) = s1.tail(n);
    x_.second[n] = 1;
    stepper_.do_step(std::ref(force_), x_, t, h);
    s2.head(n) = x_.first.head(n);
    s2.tail(n) = x_.second.head(n);
    return {};
  }

 private:
  odeint::symplectic_rkn_sb3a_mclachlan<State> stepper_;
  Force force_;
  State zero_;
  std::pair<State, State> x_;
};

}  // namespace

SolverEntry odeint_mclachlan4_solver() {
  return {"odeint-mclachlan4", "Boost.Odeint symplectic_rkn_sb3a_mclachlan, order 4", "odeint",
          [] { return Parameters{}; },
          [](const Parameters&) { return std::make_unique<OdeintMcLachlan4>(); },
          SolverProperties{.order = 4,
                           .f_evals_per_step = 6,
                           .needs_mechanical = true,
                           .needs_position_only_forces = true,
                           .symplectic = true,
                           .time_reversible = true}};
}

}  // namespace solverlab
