// A solver registered at run time with the same properties as an existing one (its twin:
// the same entry under another name, register_solver, solvers/registry.h) must not change
// what any test says about the original: the experiments choose solvers by their declared
// properties, never by name or by their place in the registry.
//
// SOLVERLAB_TEST_TWINS=rk4,velocity-verlet registers a twin of each listed solver,
// "registered-twin-<name>", during static initialisation, before GoogleTest instantiates the
// registry-parameterised tests: the whole binary then runs with the twins, and the ctest entry
// TwinSolvers.EveryUnitTestPassesWithTwinsRegistered (tests/CMakeLists.txt) runs every unit
// test that way. Without the variable this file's own test registers twins of every
// compiled-in solver in its process and checks the experiments' choices directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "experiments/case_helpers.h"
#include "solvers/registry.h"
#include "support/names.h"

namespace solverlab {
namespace {

const std::string twin_prefix = "registered-twin-";

SolverEntry twin_of(const SolverEntry& original, const std::string& name) {
  SolverEntry twin = original;
  twin.name = name;
  twin.summary = "twin of " + original.name + " (registered at run time by the tests)";
  return twin;
}

// The twins SOLVERLAB_TEST_TWINS asks for, registered before main.
int register_twins_from_environment() {
  const char* list = std::getenv("SOLVERLAB_TEST_TWINS");
  if (!list) return 0;
  int count = 0;
  for (const auto& name : split_list(list)) {
    register_solver(twin_of(find_solver(name), twin_prefix + name));
    ++count;
  }
  return count;
}
const int twins_from_environment = register_twins_from_environment();

bool is_twin(const std::string& name) { return name.rfind(twin_prefix, 0) == 0; }

// The choices with every twin's name replaced by its original's: with twins registered, each
// original appears twice where it was chosen (once as itself, once as its twin).
std::vector<std::string> originals(std::vector<std::string> names) {
  for (auto& n : names)
    if (is_twin(n)) n = n.substr(twin_prefix.size());
  return names;
}

// Every list the experiments choose solvers by (experiments/case_helpers.h).
std::vector<std::vector<std::string>> choices() {
  return {showcase_solvers(1), showcase_solvers(2), showcase_solvers(3), trajectory_panel_solvers()};
}

// A twin has what its original has, so wherever the original is chosen the twin is chosen
// beside it, and nothing else changes: the choices with twins are the choices without them,
// each chosen original followed (after every compiled-in solver, where the registry puts
// run-time registrations) by its twin.
TEST(TwinSolvers, AreChosenWhereverTheirOriginalIsAndChangeNoOtherChoice) {
  if (twins_from_environment > 0) GTEST_SKIP() << "twins registered at start-up: the choices before them are unknown";
  const auto before = choices();
  std::vector<std::string> compiled_in;
  for (const auto& e : solver_registry())
    if (e.name.rfind("registered-", 0) != 0) compiled_in.push_back(e.name);
  for (const auto& name : compiled_in) register_solver(twin_of(find_solver(name), twin_prefix + name));
  const auto after = choices();
  ASSERT_EQ(after.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) {
    SCOPED_TRACE("choice " + std::to_string(i) + ": " + join_words(before[i]));
    std::vector<std::string> expected = before[i];
    for (const auto& name : before[i]) expected.push_back(name);  // the twins, in the originals' order
    EXPECT_EQ(originals(after[i]), expected) << join_words(after[i]);
    EXPECT_FALSE(before[i].empty());
  }
}

// The twins the environment asked for are in the registry, each with its original's family,
// options and properties, and make builds them.
TEST(TwinSolvers, FromTheEnvironmentAreRegisteredAsTheirOriginals) {
  if (twins_from_environment == 0) GTEST_SKIP() << "SOLVERLAB_TEST_TWINS is not set";
  int found = 0;
  for (const auto& e : solver_registry()) {
    if (!is_twin(e.name)) continue;
    ++found;
    const SolverEntry& original = find_solver(e.name.substr(twin_prefix.size()));
    EXPECT_EQ(e.family, original.family);
    EXPECT_EQ(property_words(e.properties), property_words(original.properties));
    EXPECT_EQ(make_solver(e.name)->order(), make_solver(original.name)->order());
  }
  EXPECT_EQ(found, twins_from_environment);
}

}  // namespace
}  // namespace solverlab
