// register_solver (solvers/registry.h): a solver added at run time by a program that links
// the library is a solver like the compiled-in ones -- make_solver builds it, the listings
// show it, the registry-parameterised tests test it -- and a bad registration is refused.
//
// "registered-heun" is registered here during static initialisation, before GoogleTest
// instantiates the parameterised tests (InitGoogleTest evaluates their generators), so the
// order tests of solver_order_test.cpp and the stability-function tests run on it too:
// RegisterSolver.ThePerSolverTestsAreInstantiatedForIt checks that they were.
// Names registered by tests start with "registered-" (suite_test skips them: the suite it
// reads was written by the solverlab binary, which does not have them).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "examples/consumer/heun.h"
#include "experiments/case_helpers.h"
#include "experiments/metrics/order_check.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

// The consumer example's Heun (examples/consumer/heun.h), as a user of the library writes it.
SolverEntry heun_entry(const std::string& name) { return consumer::heun_entry(name, "test"); }

const SolverEntry& registered_at_start = register_solver(heun_entry("registered-heun"));

std::vector<std::string> registry_names() {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) names.push_back(e.name);
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(RegisterSolver, ARegisteredSolverIsMadeAndListedLikeACompiledInOne) {
  EXPECT_EQ(&find_solver("registered-heun"), &registered_at_start);
  EXPECT_EQ(registered_at_start.family, "test");
  auto solver = make_solver("registered-heun");
  EXPECT_EQ(solver->name(), "registered-heun");
  EXPECT_EQ(solver->spec(), "registered-heun");
  EXPECT_EQ(solver->order(), 2);
  // After every compiled-in solver, in the registry and in the listings built from it.
  const auto names = registry_names();
  const auto at = std::find(names.begin(), names.end(), "registered-heun");
  ASSERT_NE(at, names.end());
  EXPECT_GT(at - names.begin(), std::find(names.begin(), names.end(), "cvode-adams") - names.begin());
  EXPECT_TRUE(contains(testing::fixed_step_solvers(), "registered-heun"));
  EXPECT_TRUE(contains(solvers_for(*make_problem("harmonic"), SolverKind::fixed_step), "registered-heun"));
  EXPECT_EQ(solver_family("registered-heun"), "test");
  // An empty options function means no options: a setting is refused by name.
  EXPECT_THROW(make_solver("registered-heun:iterations=2"), UsageError);
}

TEST(RegisterSolver, ItPassesTheOrderCheck) {
  const OrderCheck c = check_order("harmonic", {}, "registered-heun");
  EXPECT_TRUE(c.passed) << c.summary();
  EXPECT_EQ(c.declared_order, 2);
}

// The registry-parameterised tests picked the solver up: solver_order_test.cpp's three
// scenes (and stability_function_test.cpp's per-solver loop, which reads the registry in its
// body) include it. Other suites parameterised over the registry may pick it up too.
TEST(RegisterSolver, ThePerSolverTestsAreInstantiatedForIt) {
  std::set<std::string> suites;
  const auto& unit = *::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit.total_test_suite_count(); ++i) {
    const auto& suite = *unit.GetTestSuite(i);
    for (int j = 0; j < suite.total_test_count(); ++j)
      if (std::string(suite.GetTestInfo(j)->name()).ends_with("/registered_heun")) suites.insert(suite.name());
  }
  for (const char* expected : {"Registry/OnHarmonic", "Registry/OnForcedOscillator", "Registry/OnDahlquist"})
    EXPECT_EQ(suites.count(expected), 1u) << expected;
}

// Named "registered-...", as every solver only this test process registers is: the suite
// tests, which compare with what the solverlab binary wrote, skip those.
TEST(RegisterSolver, ASolverRegisteredLaterIsFoundFromThenOn) {
  EXPECT_THROW(find_solver("registered-late-heun"), UsageError);
  const auto before = solver_registry().size();
  const SolverEntry& rk4 = find_solver("rk4");
  register_solver(heun_entry("registered-late-heun"));
  EXPECT_EQ(solver_registry().size(), before + 1);
  EXPECT_EQ(make_solver("registered-late-heun")->order(), 2);
  EXPECT_EQ(&find_solver("rk4"), &rk4);  // earlier entries stay where they were
}

// The message of the std::invalid_argument that `register` throws.
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(RegisterSolver, ANameThatExistsIsRefused) {
  const auto before = solver_registry().size();
  EXPECT_EQ(refusal([] { register_solver(heun_entry("rk4")); }),
            "register_solver: cannot register solver 'rk4': the name is taken (by the hand-written "
            "solver: classical fourth-order Runge-Kutta); choose another");
  EXPECT_NE(refusal([] { register_solver(heun_entry("registered-heun")); }).find("the name is taken"),
            std::string::npos);
  EXPECT_EQ(solver_registry().size(), before);
  EXPECT_EQ(make_solver("rk4")->order(), 4);  // still the compiled-in one
}

TEST(RegisterSolver, AnEmptyOrUnparsableNameNoMakeOrNoOrderIsRefused) {
  const auto before = solver_registry().size();
  EXPECT_EQ(refusal([] { register_solver(heun_entry("")); }), "register_solver: a solver needs a name");
  for (const char* bad : {"my:heun", "my,heun", "my=heun", "my heun", "heun\n"})
    EXPECT_NE(refusal([&] { register_solver(heun_entry(bad)); }).find("may not hold white space"),
              std::string::npos)
        << bad;
  SolverEntry no_make = heun_entry("no-make");
  no_make.make = nullptr;
  EXPECT_EQ(refusal([&] { register_solver(no_make); }),
            "register_solver: cannot register solver 'no-make': it has no make function");
  SolverEntry no_order = heun_entry("no-order");
  no_order.properties.order = {};
  EXPECT_NE(refusal([&] { register_solver(no_order); }).find("it declares no order"), std::string::npos);
  EXPECT_EQ(solver_registry().size(), before);
}

}  // namespace
}  // namespace solverlab
