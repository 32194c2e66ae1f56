// odeint-mclachlan4 -- boost::numeric::odeint::symplectic_rkn_sb3a_mclachlan<State>,
// McLachlan's 6-stage symmetric composition (SIAM J. Sci. Comput. 16 (1995) 151) on
// the pair (q, p) with p = v (unit mass) and a force function of q only.
// Order 4, 6 acceleration evaluations per step (one per stage, counted through System).
// Traps handled (docs/library-traps.md): symplectic steppers assume an autonomous system with
// position-only forces: problems with forces_depend_on_velocity() are refused
// (check_fits and step), and the force is evaluated at the step's start time t with
// v = 0, exact only for autonomous scenes. No state is kept between steps.
// Source: odeint docs, "Symplectic solvers".
#include "solvers/references/odeint_adapter.h"

namespace solverlab {
namespace {

namespace odeint = boost::numeric::odeint;

struct Force {  // dp/dt = a(q), the form odeint's single-function symplectic system takes
  System* sys = nullptr;
  double t = 0;
  const State* zero = nullptr;
  void operator()(const State& q, State& dpdt) const { sys->acceleration(t, q, *zero, dpdt); }
};

class OdeintMcLachlan4 final : public Solver {
 public:
  int order() const override { return 4; }
  int f_evals_per_step() const override { return 6; }
  bool needs_mechanical() const override { return true; }
  bool needs_position_only_forces() const override { return true; }
  void reset(System& sys, double, const State&, double) override {
    const int n = sys.position_count();
    x_.first.resize(n);
    x_.second.resize(n);
    zero_ = State::Zero(n);
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    if (sys.problem().forces_depend_on_velocity())
      return StepResult::fail(name() + " needs position-only forces; " + sys.problem().name() +
                              " has velocity-dependent ones");
    const int n = sys.position_count();
    force_ = {&sys, t, &zero_};
    x_.first = s1.head(n);
    x_.second = s1.tail(n);
    stepper_.do_step(std::ref(force_), x_, t, h);
    s2.head(n) = x_.first;
    s2.tail(n) = x_.second;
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
          [](const Parameters&) { return std::make_unique<OdeintMcLachlan4>(); }};
}

}  // namespace solverlab
