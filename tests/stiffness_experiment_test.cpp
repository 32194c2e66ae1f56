// The stiffness experiment's crossover (experiments/stiffness_experiment.h) on costs worked out
// by hand. Explicit cost 10 sqrt(K) (a stability-limited step ~ 1/omega_max ~ K^(-1/2)) against
// an implicit cost of 1000 at every K: they are equal at 10 sqrt(K) = 1000, K = 1e4, and the
// log-log interpolation between K = 1e3 and 1e5 is exact for a power law, so it finds 1e4.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/stiffness_experiment.h"
#include "support/format.h"

namespace solverlab {
namespace {

CsvTable table(const std::vector<CsvRow>& rows) {
  return CsvTable{"stiffness-test", {"value", "solver", "implicit", "met", "rhs_evals", "parameter"}, rows};
}
CsvRow run(double k, const std::string& solver, bool implicit, double cost, bool met = true) {
  return {format_number(k), solver, implicit ? "1" : "0", met ? "1" : "0", format_number(cost), "K"};
}

TEST(StiffnessCrossover, APowerLawCrossesWhereTheCostsAreEqual) {
  std::vector<CsvRow> rows;
  for (double k : {1e2, 1e3, 1e5, 1e6}) {
    rows.push_back(run(k, "rk4", false, 10 * std::sqrt(k)));
    rows.push_back(run(k, "rk4-twice", false, 20 * std::sqrt(k)));  // never the cheapest
    rows.push_back(run(k, "implicit-euler", true, 1000));
  }
  const auto sides = side_costs(table(rows), "rhs_evals");
  ASSERT_EQ(sides.size(), 4u);
  EXPECT_EQ(sides[0].explicit_solver, "rk4");
  const Crossover c = crossover(sides);
  ASSERT_TRUE(c.value);
  EXPECT_NEAR(*c.value, 1e4, 1e-6 * 1e4);
  const std::string text = crossover_text(sides, "K");
  EXPECT_EQ(text.rfind("K = ", 0), 0u) << text;
  EXPECT_NE(text.find("(between " + format_number(1e3) + " and " + format_number(1e5) + ")"), std::string::npos) << text;
}

// The flip: an implicit side that is always dearer never crosses; one that is cheaper at the
// smallest K already is says so; an explicit side that stops meeting the target hands over there.
TEST(StiffnessCrossover, NoneWhenImplicitStaysDearerAndFromTheStartWhenItIsCheaper) {
  std::vector<CsvRow> dearer, cheaper, gone;
  for (double k : {1e2, 1e4, 1e6}) {
    dearer.push_back(run(k, "rk4", false, 10 * std::sqrt(k)));
    dearer.push_back(run(k, "implicit-euler", true, 1e6));
    cheaper.push_back(run(k, "rk4", false, 10 * std::sqrt(k)));
    cheaper.push_back(run(k, "implicit-euler", true, 1));
    gone.push_back(run(k, "rk4", false, 10 * std::sqrt(k), k < 1e6));  // not met at 1e6
    gone.push_back(run(k, "implicit-euler", true, 1e5));
  }
  EXPECT_FALSE(crossover(side_costs(table(dearer), "rhs_evals")).value);
  EXPECT_EQ(crossover_text(side_costs(table(dearer), "rhs_evals"), "K"), "none up to K = " + format_number(1e6));
  const Crossover from_start = crossover(side_costs(table(cheaper), "rhs_evals"));
  EXPECT_TRUE(from_start.from_start);
  EXPECT_FALSE(from_start.value);
  const Crossover handed = crossover(side_costs(table(gone), "rhs_evals"));
  ASSERT_TRUE(handed.value);
  EXPECT_EQ(*handed.value, 1e6);
}

// The flip of from_start: an implicit side that misses the target at the smallest K (its step
// budget is spent) is dearer there, not absent, so a win at the next K is a crossing at that K.
TEST(StiffnessCrossover, AnImplicitSideThatMissesTheTargetFirstCrossesWhereItFirstWins) {
  std::vector<CsvRow> rows;
  for (double k : {1e2, 1e4, 1e6}) {
    rows.push_back(run(k, "rk4", false, 10 * std::sqrt(k)));
    rows.push_back(run(k, "implicit-euler", true, 1, k > 1e2));  // not met at 1e2
  }
  const auto sides = side_costs(table(rows), "rhs_evals");
  ASSERT_EQ(sides.size(), 3u);
  const Crossover c = crossover(sides);
  EXPECT_FALSE(c.from_start);
  ASSERT_TRUE(c.value);
  EXPECT_EQ(*c.value, 1e4);
  EXPECT_EQ(crossover_text(sides, "K"),
            "K = " + format_significant(1e4, 2) + " (between " + format_number(1e2) + " and " + format_number(1e4) + ")");
}

// A run that missed the target is never a side's cheapest, however cheap.
TEST(StiffnessCrossover, AnUnmetRunIsNeverTheCheapest) {
  const auto sides = side_costs(table({run(1e2, "euler", false, 1, false), run(1e2, "rk4", false, 500),
                                       run(1e2, "implicit-euler", true, 2, false)}),
                                "rhs_evals");
  ASSERT_EQ(sides.size(), 1u);
  EXPECT_EQ(sides[0].explicit_solver, "rk4");
  EXPECT_FALSE(sides[0].implicit_cost);
}

}  // namespace
}  // namespace solverlab
