// The panels a figure of one curve per solver is split into (experiments/solver_groups.h): a
// panel per family, none with more than max_curves_per_panel curves, every solver in exactly
// one, in the order given. Over the whole registry (a new solver is checked by registering
// it), and on lists built from one solver's option specs, so that the split is tested whatever
// the registry holds.
#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/solver_groups.h"
#include "solvers/registry.h"

namespace solverlab {
namespace {

const SolverEntry& entry_of(const std::string& spec) { return find_solver(spec.substr(0, spec.find(':'))); }

TEST(SolverGroups, EveryRegisteredSolverIsInOnePanelOfOneFamilyAndAtMostEightCurves) {
  std::vector<std::string> all;
  for (const auto& e : solver_registry()) all.push_back(e.name);
  const auto groups = family_groups(all);
  std::vector<std::string> seen;
  for (const auto& g : groups) {
    EXPECT_FALSE(g.solvers.empty()) << g.title;
    EXPECT_LE(g.solvers.size(), max_curves_per_panel) << g.title;
    for (const auto& s : g.solvers) {
      EXPECT_EQ(entry_of(s).family, entry_of(g.solvers[0]).family) << g.title << ": " << s;
      EXPECT_EQ(g.title.rfind(entry_of(s).family, 0), 0u) << g.title << ": " << s;
      seen.push_back(s);
    }
    // In the order given.
    for (size_t i = 1; i < g.solvers.size(); ++i)
      EXPECT_LT(std::find(all.begin(), all.end(), g.solvers[i - 1]), std::find(all.begin(), all.end(), g.solvers[i]))
          << g.title;
  }
  std::sort(seen.begin(), seen.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(seen, all);
}

// k = 1..n corrections of one hand-written explicit solver: n specs of one family, all explicit.
std::vector<std::string> specs(int n) {
  std::vector<std::string> out;
  for (int k = 1; k <= n; ++k) out.push_back("backwind-euler:iterations=" + std::to_string(k));
  return out;
}

TEST(SolverGroups, AFamilyOfEightIsOnePanelAndOfTwelveTwoOfSix) {
  const std::string family = entry_of("backwind-euler").family;
  ASSERT_FALSE(entry_of("backwind-euler").properties.implicit);
  const auto eight = family_groups(specs(int(max_curves_per_panel)));
  ASSERT_EQ(eight.size(), 1u);
  EXPECT_EQ(eight[0].title, family);
  EXPECT_EQ(eight[0].solvers, specs(int(max_curves_per_panel)));
  // 12 > 8: the explicit part of the family in ceil(12 / 8) = 2 equal chunks of 6.
  const auto twelve = family_groups(specs(12));
  ASSERT_EQ(twelve.size(), 2u);
  EXPECT_EQ(twelve[0].title, family + ", explicit (1 of 2)");
  EXPECT_EQ(twelve[1].title, family + ", explicit (2 of 2)");
  EXPECT_EQ(twelve[0].solvers.size(), 6u);
  EXPECT_EQ(twelve[1].solvers.size(), 6u);
  EXPECT_EQ(twelve[0].solvers.front(), specs(12).front());
  EXPECT_EQ(twelve[1].solvers.back(), specs(12).back());
}

TEST(SolverGroups, ALargeFamilySplitsIntoItsExplicitAndItsImplicitSolvers) {
  // Nine specs: eight explicit, one implicit, of one family (the implicit one of the family of
  // backwind-euler, found in the registry).
  const std::string family = entry_of("backwind-euler").family;
  std::string implicit;
  for (const auto& e : solver_registry())
    if (e.family == family && e.properties.implicit) implicit = e.name;
  if (implicit.empty()) GTEST_SKIP() << "no implicit solver in the family " << family;
  auto nine = specs(8);
  nine.insert(nine.begin() + 3, implicit);
  const auto groups = family_groups(nine);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].title, family + ", explicit");
  EXPECT_EQ(groups[0].solvers, specs(8));
  EXPECT_EQ(groups[1].title, family + ", implicit");
  EXPECT_EQ(groups[1].solvers, std::vector<std::string>{implicit});
}

}  // namespace
}  // namespace solverlab
