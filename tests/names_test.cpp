// support/names.h: registry lookups suggest the name a typo was meant to be, and only then.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/names.h"

namespace solverlab {
namespace {

const std::vector<std::string> problems = {"harmonic", "dahlquist", "forced-oscillator", "kepler",
                                           "spring-pendulum", "rope-chain", "bouncing-ball"};
const std::vector<std::string> solvers = {"euler", "midpoint", "rk3", "rk4", "ab2", "odeint-rk4"};

TEST(Names, ATypoSuggestsTheNameItWasMeantToBe) {
  EXPECT_EQ(close_names("keplr", problems), std::vector<std::string>{"kepler"});      // deletion
  EXPECT_EQ(close_names("ekpler", problems), std::vector<std::string>{"kepler"});     // swap
  EXPECT_EQ(close_names("rk44", solvers), std::vector<std::string>{"rk4"});           // insertion
  EXPECT_EQ(close_names("rope", problems), std::vector<std::string>{"rope-chain"});   // a prefix
  EXPECT_EQ(did_you_mean("keplr", problems), " did you mean 'kepler'?");
}

TEST(Names, AFarNameSuggestsNothing) {
  // Edit distance above a third of the name's length is not a typo: no guess is offered.
  EXPECT_TRUE(close_names("lorenz", problems).empty());
  EXPECT_TRUE(close_names("xyz", solvers).empty());
  EXPECT_EQ(did_you_mean("", solvers), "");
}

TEST(Names, FindByNameNamesTheSuggestionAndTheValidOnes) {
  struct Entry { std::string name; };
  const std::vector<Entry> entries = {{"energy"}, {"stability"}, {"convergence"}};
  EXPECT_EQ(&find_by_name(entries, "stability", "experiment"), &entries[1]);
  try {
    find_by_name(entries, "convergance", "experiment");
    FAIL() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown experiment 'convergance'; did you mean 'convergence'? "
                                     "valid: energy, stability, convergence");
  }
}

TEST(Names, SplitListKeepsEmptyFields) {
  EXPECT_EQ(split_list("a,b,,c"), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(split_list(""), std::vector<std::string>{""});
  EXPECT_EQ(split_list("1e-3:1e-1", ':'), (std::vector<std::string>{"1e-3", "1e-1"}));
}

}  // namespace
}  // namespace solverlab
