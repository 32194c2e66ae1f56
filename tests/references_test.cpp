// The references (solvers/references/) against theory: every fixed-step one shows its declared order
// on harmonic, every adaptive one meets its tolerance against an exact solution, and
// same-method pairs (rk4 / odeint-rk4, velocity-verlet / odeint-velocity-verlet) give the
// same trajectory. Parameterised over the registry: registering a reference tests it.
#include <gtest/gtest.h>

#include <numbers>

#include "reference_helpers.h"
#include "solvers/adaptive_solver.h"

namespace solverlab {
namespace {

using testing::final_error;
using testing::fitted_order;

class FixedStepReference : public ::testing::TestWithParam<std::string> {};

// Global error at t = 1 over 5 halvings of dt; the fitted slope must equal the declared
// order within 0.15, both ways (docs/architecture.md: two-sided order tests).
TEST_P(FixedStepReference, ShowsDeclaredOrderOnHarmonic) {
  auto problem = make_problem("harmonic");
  auto solver = make_solver(GetParam());
  std::vector<double> dts, errors;
  for (double dt = 0.1; dt > 0.006; dt /= 2) {
    dts.push_back(dt);
    errors.push_back(final_error(*problem, GetParam(), dt, 1.0));
    ASSERT_TRUE(std::isfinite(errors.back())) << GetParam() << " dt=" << dt;
  }
  const double measured = fitted_order(dts, errors);
  RecordProperty("measured_order", std::to_string(measured));
  EXPECT_NEAR(measured, solver->order(), 0.15) << GetParam();
}

// The harness's counters, not the library's: N steps cost f_evals_per_step * N plus the
// start-up evaluations the method's theory predicts (velocity Verlet's first a1; AB2's
// runge_kutta4 first step costs 4, not 1).
TEST_P(FixedStepReference, CountsEvaluationsThroughSystem) {
  auto problem = make_problem("harmonic");
  auto solver = make_solver(GetParam());
  if (solver->properties().iterates_to_convergence) GTEST_SKIP() << "Newton iterations: count varies";
  ASSERT_TRUE(solver->f_evals_per_step()) << GetParam() << " declares no f-evaluations per step";
  const long n = 100;
  long startup = 0;
  if (GetParam() == "odeint-velocity-verlet") startup = 1;
  if (GetParam() == "odeint-ab2") startup = 3;
  RunResult r;
  final_error(*problem, GetParam(), 0.01, 1.0, &r);
  EXPECT_EQ(r.steps, n);
  EXPECT_EQ(r.f_evals, *solver->f_evals_per_step() * n + startup) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Registry, FixedStepReference,
                         ::testing::ValuesIn(testing::references(false)),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

class AdaptiveReference : public ::testing::TestWithParam<std::string> {};

// The allowance per period and unit tolerance. GSL's multistep msadams/msbdf do not meet
// 10 tol per period on harmonic (measured at 1e-8 over 10 periods: 120 and 174 tol per
// period, same with driver_apply to output times): their local criterion is per step and
// their global error accumulates; they get 1000 and must still converge with tol.
// CVODE's BDF and Adams likewise (same measurement: 49 and 73 tol per period; their WRMS
// local test is also an average over the components, not a max).
double allowance(const std::string& name) {
  return name == "gsl-msadams" || name == "gsl-msbdf" || name == "cvode-bdf" ||
                 name == "cvode-adams"
             ? 1000
             : 10;
}

// Harmonic over 10 periods at tol = rtol = atol: final error <= 10 tol per period.
TEST_P(AdaptiveReference, MeetsToleranceOnHarmonic) {
  auto problem = make_problem("harmonic");
  const double tol = 1e-8, periods = 10, t_end = periods * 2 * std::numbers::pi;
  const std::string spec = GetParam() + ":rtol=1e-8,atol=1e-8";
  RunResult r;
  const double error = final_error(*problem, spec, 0, t_end, &r);
  RecordProperty("f_evals", std::to_string(r.f_evals));
  EXPECT_FALSE(r.failed) << r.failure;
  EXPECT_DOUBLE_EQ(r.t_final, t_end);
  EXPECT_LE(error, allowance(GetParam()) * tol * periods) << GetParam() << " f_evals=" << r.f_evals;
  // Tolerance proportionality: 100 x tighter gives at least 10 x smaller error.
  EXPECT_LE(final_error(*problem, GetParam() + ":rtol=1e-10,atol=1e-10", 0, t_end), error / 10)
      << GetParam();
}

// Kepler (e = 0.6, from pericentre, exact solution) once it is registered.
TEST_P(AdaptiveReference, MeetsToleranceOnKepler) {
  if (!testing::has_problem("kepler")) GTEST_SKIP() << "kepler is not registered yet";
  auto problem = make_problem("kepler", {"eccentricity=0.6"});
  // The period from the initial state: mu = |a| r^2, a_axis = -mu / (2E).
  System sys(*problem);
  const State s0 = problem->initial_state();
  const int n = problem->position_count();
  State a(n);
  sys.acceleration(0, s0.head(n), s0.tail(n), a);
  const double r = s0.head(n).norm(), mu = a.norm() * r * r;
  const double axis = -mu / (2 * (0.5 * s0.tail(n).squaredNorm() - mu / r));
  const double period = 2 * std::numbers::pi * std::sqrt(axis * axis * axis / mu);
  // The bound "final error <= 10 x tol x orbits" does not hold on kepler: a local
  // (per-step) tolerance lets the energy, hence the orbital phase, drift, so the position
  // error grows secularly. Measured at tol = 1e-8 over 10 orbits (error / (tol x orbits)):
  // gsl-rk8pd 72, odeint-dopri5 474, odeint-bulirsch-stoer 1222, odeint-rkf78 1480,
  // gsl-rkf45 6700, gsl-msadams 9800, gsl-msbdf 59000. What a tolerance does promise is
  // proportionality: 100 x tighter must give at least 10 x smaller error.
  const double orbits = 10;
  const double error = final_error(*problem, GetParam() + ":rtol=1e-8,atol=1e-8", 0,
                                   orbits * period);
  EXPECT_LE(final_error(*problem, GetParam() + ":rtol=1e-10,atol=1e-10", 0, orbits * period),
            error / 10)
      << GetParam();
  if (GetParam() == "odeint-rkf78" || GetParam() == "gsl-rk8pd") {
    EXPECT_LE(final_error(*problem, GetParam() + ":rtol=1e-13,atol=1e-13", 0, orbits * period),
              1e-10)
        << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, AdaptiveReference,
                         ::testing::ValuesIn(testing::references(true)),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

// Same method, same h: the library and the hand-written solver give one trajectory.
void expect_same_trajectory(const Problem& p, const std::string& a, const std::string& b,
                            double dt, double t_end) {
  RunResult ra, rb;
  final_error(p, a, dt, t_end, &ra);
  final_error(p, b, dt, t_end, &rb);
  ASSERT_FALSE(ra.failed || rb.failed);
  const double scale = std::max(1.0, ra.final_state.lpNorm<Eigen::Infinity>());
  EXPECT_LE((ra.final_state - rb.final_state).lpNorm<Eigen::Infinity>(), 1e-12 * scale)
      << a << " vs " << b;
}

TEST(SameMethod, Rk4AndOdeintRk4OnHarmonic) {
  expect_same_trajectory(*make_problem("harmonic"), "rk4", "odeint-rk4", 0.01, 10);
}
TEST(SameMethod, VelocityVerletAndOdeintOnHarmonic) {
  expect_same_trajectory(*make_problem("harmonic"), "velocity-verlet", "odeint-velocity-verlet",
                         0.01, 10);
}
TEST(SameMethod, OnKepler) {
  if (!testing::has_problem("kepler")) GTEST_SKIP() << "kepler is not registered yet";
  auto kepler = make_problem("kepler", {"eccentricity=0.6"});
  expect_same_trajectory(*kepler, "rk4", "odeint-rk4", 0.001, 10);
  expect_same_trajectory(*kepler, "velocity-verlet", "odeint-velocity-verlet", 0.001, 10);
}

}  // namespace
}  // namespace solverlab
