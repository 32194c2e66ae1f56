// Every registered fixed-step solver is the method it claims to be: the order observed
// from a log-log fit of the global error at t = 1 over four step sizes equals its
// declared order within 0.15 -- two-sided, unlike odeint's own order tests (docs/architecture.md).
// Parameterised over the registry: a new solver is tested by registering it, in
// solver_list.inc or with register_solver before the tests are instantiated
// (solver_registration_test.cpp registers one at static initialisation, and it is here). Each solver
// runs on two scenes it fits: harmonic and forced-oscillator (mechanical, the second one
// time-dependent, so a stage evaluated at the wrong time loses the order), and the
// non-mechanical ones also on dahlquist.
#include <gtest/gtest.h>

#include "experiments/metrics/order_check.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

// Solver specs: every registered solver with its default options, plus the option
// settings that change the declared order or the start. Mechanical-only solvers
// (Verlet-type) are left out for the first-order scene.
std::vector<std::string> specs(bool mechanical_problem) {
  std::vector<std::string> all = testing::fixed_step_solvers();
  for (const char* extra :
       {"ab2:start=euler", "backwind-euler:iterations=0", "backwind-euler:iterations=2",
        "backwind-euler:iterations=5", "backwind-midpoint:iterations=0",
        "backwind-midpoint:iterations=3", "position-verlet:start=motionless"})
    all.push_back(extra);
  if (!mechanical_problem)
    std::erase_if(all, [](const std::string& s) { return make_solver(s)->properties().needs_mechanical; });
  return all;
}

struct Case {
  std::string problem;
  std::vector<std::string> settings;
};

// The check itself is the library's (experiments/metrics/order_check.h), which
// examples/consumer/ also runs on the integrator it registers.
class SolverOrder : public ::testing::TestWithParam<std::string> {
 protected:
  void check(const Case& c) {
    const OrderCheck result = check_order(c.problem, c.settings, GetParam());
    EXPECT_TRUE(result.passed) << result.summary();
  }
};

class OnHarmonic : public SolverOrder {};
class OnForcedOscillator : public SolverOrder {};
class OnDahlquist : public SolverOrder {};
TEST_P(OnHarmonic, MeasuredOrderIsDeclaredOrder) { check({"harmonic", {}}); }
// At its defaults: driven at 1.7 times its natural frequency, from rest (v0 = 0, which
// position-verlet:start=motionless's declared order 1 assumes).
TEST_P(OnForcedOscillator, MeasuredOrderIsDeclaredOrder) { check({"forced-oscillator", {}}); }
// A complex lambda with both a decaying and an oscillating part.
TEST_P(OnDahlquist, MeasuredOrderIsDeclaredOrder) {
  check({"dahlquist", {"lambda_re=-0.5", "lambda_im=2"}});
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n;
  for (char c : info.param) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Registry, OnHarmonic, ::testing::ValuesIn(specs(true)), test_name);
INSTANTIATE_TEST_SUITE_P(Registry, OnForcedOscillator, ::testing::ValuesIn(specs(true)),
                         test_name);
INSTANTIATE_TEST_SUITE_P(Registry, OnDahlquist, ::testing::ValuesIn(specs(false)), test_name);

// The course's iterative backwind Euler with one iteration is Heun's method -- order 2,
// although it is built from Euler steps -- and more iterations fall back to order 1,
// tending to backward Euler (solvers/backwind_euler.cpp derives R_k(z)).
TEST(BackwindEuler, OneIterationIsSecondOrderLikeHeun) {
  EXPECT_EQ(make_solver("backwind-euler:iterations=1")->order(), 2);
  EXPECT_EQ(make_solver("backwind-euler:iterations=2")->order(), 1);
}

}  // namespace
}  // namespace solverlab
