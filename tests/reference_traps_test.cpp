// One test per trap of docs/library-traps.md that applies to the references, with
// expected values from theory or exact solutions, plus contact location for adaptive
// references on a test-only ball (exact bounce times known).
#include <gtest/gtest.h>

#include <gsl/gsl_odeiv2.h>

#include <cmath>
#include <limits>

#include "reference_helpers.h"
#include "solvers/adaptive_solver.h"
#include "solvers/references/gsl_adapter.h"
#include "solvers/references/odeint_adapter.h"
#include "support/errors.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

using testing::final_error;
using testing::fitted_order;
namespace odeint = boost::numeric::odeint;

// Trap: adams_bashforth<2> default-started, stepping in place, is ~first order in 1.74;
// odeint-ab2 (initialised with runge_kutta4) is second order.
TEST(ReferenceTraps, DefaultStartedAdamsBashforthIsTheGuardedTrap) {
  auto problem = make_problem("harmonic");
  std::vector<double> dts, raw, guarded;
  for (double dt = 0.1; dt > 0.006; dt /= 2) {
    System sys(*problem);
    odeint_glue::Derivative f{&sys};
    odeint::adams_bashforth<2, State> ab2;
    State x = problem->initial_state(), exact;
    const long n = std::lround(1.0 / dt);
    for (long i = 0; i < n; ++i) ab2.do_step(std::ref(f), x, double(i) * dt, dt);
    problem->exact(1.0, exact);
    dts.push_back(dt);
    raw.push_back((x - exact).lpNorm<Eigen::Infinity>());
    guarded.push_back(final_error(*problem, "odeint-ab2", dt, 1.0));
  }
  RecordProperty("raw_order", std::to_string(fitted_order(dts, raw)));
  EXPECT_NEAR(fitted_order(dts, raw), 1.0, 0.3);
  EXPECT_NEAR(fitted_order(dts, guarded), 2.0, 0.15);
}

// Trap: gsl rk4 steps by doubling: one step of h is RK4 at h/2 twice (to round-off),
// and costs 11 counted f-evaluations (GSL rk4.c: k1, 3 for the full step, 3 + 1 + 3 for
// the half steps) when called through step_apply without dydt_in/out.
TEST(ReferenceTraps, GslRk4IsRk4AtHalfStepAndCosts11) {
  auto problem = make_problem("harmonic");
  RunResult gsl, hand;
  final_error(*problem, "gsl-rk4", 0.1, 1.0, &gsl);
  final_error(*problem, "rk4", 0.05, 1.0, &hand);
  EXPECT_LE((gsl.final_state - hand.final_state).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_EQ(gsl.f_evals, 11 * gsl.steps);
  EXPECT_EQ(make_solver("gsl-rk4")->f_evals_per_step(), 11);
  // Through the driver the cost is 12 per step (docs/library-traps.md): evolve evaluates
  // dydt_in = f(t, y) before every step and rk4 does not reuse a dydt_out.
  System sys(*problem);
  GslSystem g(sys, true);
  GslDriver d(gsl_odeiv2_driver_alloc_y_new(g.get(), gsl_odeiv2_step_rk4, 0.1, 1, 1));
  State y = problem->initial_state();
  double t = 0;
  ASSERT_EQ(gsl_odeiv2_driver_apply_fixed_step(d.get(), &t, 0.1, 10, y.data()), GSL_SUCCESS);
  RecordProperty("driver_f_evals_10_steps", std::to_string(sys.f_evals()));
  EXPECT_EQ(sys.f_evals(), 12 * 10);
}

// Trap: velocity_verlet::order() says 1; the method is second order.
TEST(ReferenceTraps, VelocityVerletDeclaredAndMeasuredOrderTwo) {
  EXPECT_EQ(odeint::velocity_verlet<State>().order(), 1);  // the library's claim
  EXPECT_EQ(make_solver("odeint-velocity-verlet")->order(), 2);
  auto problem = make_problem("harmonic");
  std::vector<double> dts, errors;
  for (double dt = 0.1; dt > 0.006; dt /= 2) {
    dts.push_back(dt);
    errors.push_back(final_error(*problem, "odeint-velocity-verlet", dt, 1.0));
  }
  EXPECT_NEAR(fitted_order(dts, errors), 2.0, 0.15);
}


// Trap: GSL's default handler aborts. Every reference records a failure and returns.
TEST(ReferenceTraps, LibraryFailuresBecomeOutcomesNotAborts) {
  testing::NanAfterHalf problem;
  for (const auto& name : testing::references(true)) {
    auto solver = make_solver(name);
    RunOptions o;
    o.t_end = 1;
    RunResult r = simulate(problem, *solver, o);
    EXPECT_TRUE(r.failed) << name;
    EXPECT_LE(r.t_final, 0.5 + 1e-12) << name;
    EXPECT_TRUE(r.final_state.allFinite()) << name;
    if (name.rfind("gsl-", 0) == 0) {
      EXPECT_NE(r.failure.find("GSL_"), std::string::npos) << r.failure;
    }
  }
  auto rk4imp = make_solver("gsl-rk4imp");
  RunResult r = simulate(problem, *rk4imp, RunOptions{0.1, 1.0});
  EXPECT_TRUE(r.failed);
  EXPECT_NE(r.failure.find("GSL_EBADFUNC"), std::string::npos) << r.failure;
}

// Step budget: too few steps allowed is a failure naming why, never a hang.
TEST(ReferenceTraps, StepBudgetIsAFailure) {
  auto problem = make_problem("harmonic");
  for (const auto& name : testing::references(true)) {
    RunResult r;
    final_error(*problem, name + ":max_steps=5,rtol=1e-12,atol=1e-12", 0, 100, &r);
    EXPECT_TRUE(r.failed) << name;
    EXPECT_LT(r.t_final, 100) << name;
    RecordProperty(name, r.failure);
  }
  RunResult r;
  final_error(*problem, "gsl-rk8pd:max_steps=5", 0.5, 100, &r);
  EXPECT_NE(r.failure.find("GSL_EMAXITER"), std::string::npos) << r.failure;
}

// Trap: integrate_const stops at 99.99 for t1 = 100, dt = 0.01. Ours end at 100 exactly.
TEST(ReferenceTraps, RunsEndExactlyAtTEnd) {
  auto problem = make_problem("harmonic");
  for (const std::string name : {"odeint-rk4", "odeint-dopri5", "odeint-rkf78", "gsl-rk8pd"}) {
    auto solver = make_solver(name);
    long rows = 0;
    double last_t = -1;
    RunResult r = simulate(*problem, *solver, RunOptions{0.01, 100.0},
                           [&](long, double t, const State&) { ++rows, last_t = t; });
    EXPECT_EQ(rows, 10001) << name;  // t = 0 and 10000 output rows
    EXPECT_EQ(last_t, 100.0) << name;
    EXPECT_EQ(r.t_final, 100.0) << name;
  }
}

// A 1D ball under gravity onto y = 0 with restitution e: bounce k at
// t_k = t_1 (1 + 2 (e + ... + e^(k-1))), t_1 = sqrt(2 h / g).
class Ball final : public Problem {
 public:
  Ball() : Problem(Parameters{}) {}
  static constexpr double g = 9.81, h = 1.0, e = 0.8;
  std::string name() const override { return "ball-1d"; }
  std::vector<std::string> component_names() const override { return {"y", "v"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{h, 0.0}}; }
  void f(double, const State& s, State& sdot) const override { sdot << s[1], -g; }
  int position_count() const override { return 1; }
  void acceleration(double, ConstVector, ConstVector, Vector a) const override { a[0] = -g; }
  bool has_jacobian() const override { return true; }
  void jacobian(double, const State&, Eigen::MatrixXd& J) const override {
    J.setZero(2, 2);
    J(0, 1) = 1;
  }
  bool has_constraints() const override { return true; }
  bool event_contacts() const override { return true; }
  double boundary_distance(const State& s) const override {
    return s[1] < 0 ? s[0] : std::numeric_limits<double>::infinity();
  }
  bool do_constraints(double t, State& s, std::vector<ContactEvent>* events) const override {
    if (!(s[0] < 0 && s[1] < 0)) return false;
    s[0] = -s[0];
    s[1] = -e * s[1];
    if (events) events->push_back({"floor", t, s});
    return true;
  }
};

TEST(ReferenceContacts, AdaptiveReferencesLocateBounces) {
  Ball ball;
  const double t1 = std::sqrt(2 * Ball::h / Ball::g);
  for (const auto& name : testing::references(true)) {
    auto solver = make_solver(name + ":rtol=1e-10,atol=1e-10");
    for (double dt : {0.0, 0.05}) {
      RunResult r = simulate(ball, *solver, RunOptions{dt, 3.0});
      ASSERT_FALSE(r.failed) << name << ": " << r.failure;
      ASSERT_GE(r.contacts.size(), 4u) << name;
      double tk = t1, sum = 0;
      for (size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(r.contacts[k].t, tk, 1e-8) << name << " bounce " << k + 1 << " dt=" << dt;
        sum += 2 * std::pow(Ball::e, double(k + 1));
        tk = t1 * (1 + sum);
      }
    }
  }
}

// Symplectic RKN needs position-only forces: a velocity-dependent problem is refused.
class Damped final : public Problem {
 public:
  Damped() : Problem(Parameters{}) {}
  std::string name() const override { return "damped"; }
  std::vector<std::string> component_names() const override { return {"x", "v"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{1.0, 0.0}}; }
  void f(double, const State& s, State& sdot) const override { sdot << s[1], -s[0] - s[1]; }
  int position_count() const override { return 1; }
  void acceleration(double, ConstVector q, ConstVector v, Vector a) const override {
    a[0] = -q[0] - v[0];
  }
  bool forces_depend_on_velocity() const override { return true; }
};

TEST(ReferenceTraps, McLachlanRefusesVelocityDependentForces) {
  Damped damped;
  auto solver = make_solver("odeint-mclachlan4");
  EXPECT_THROW(check_fits(*solver, damped), UsageError);
  RunResult r = simulate(damped, *solver, RunOptions{0.1, 1.0});
  EXPECT_TRUE(r.failed);
}

}  // namespace
}  // namespace solverlab
