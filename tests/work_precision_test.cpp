// cheapest_for_target on synthetic sweeps whose answers are worked out here by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/metrics/work_precision.h"

namespace solverlab {
namespace {

// A: error 1e-2 at 100 f, 1e-4 at 1000 f (slope -2 in log-log).
const std::vector<WorkPoint> a = {{"A", 1e-4, 1000}, {"A", 1e-2, 100}};

TEST(CostToReach, InterpolatesLogLogBetweenTheBracketingPoints) {
  // log10 c = 2 + (log10 1e-3 - log10 1e-2) (3 - 2) / (-4 - -2) = 2 + (-1)(1)/(-2) = 2.5
  const auto c = cost_to_reach(a, 1e-3);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->cost, std::pow(10.0, 2.5), 1e-9);
  EXPECT_FALSE(c->upper_bound);
  // A target between them at another place: 3e-3 gives log10 c = 2 + log10(0.3)/(-2).
  EXPECT_NEAR(cost_to_reach(a, 3e-3)->cost, std::pow(10.0, 2 - std::log10(0.3) / 2), 1e-9);
  // Exactly on a point: that point's cost.
  EXPECT_NEAR(cost_to_reach(a, 1e-4)->cost, 1000, 1e-9);
}

TEST(CostToReach, NeverExtrapolates) {
  EXPECT_FALSE(cost_to_reach(a, 1e-5));  // below the sweep's best error: not reached
  // Above the cheapest point's error: the cheapest point's cost, as a bound, not less.
  const auto c = cost_to_reach(a, 1e-1);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->cost, 100);
  EXPECT_TRUE(c->upper_bound);
}

TEST(CostToReach, FailedRunsAreNotReachedAndNotInterpolatedAcross) {
  const std::vector<WorkPoint> p = {{"B", std::nullopt, 50}, {"B", 1e-3, 400}};
  const auto c = cost_to_reach(p, 1e-2);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->cost, 400);
  EXPECT_TRUE(c->upper_bound);
  EXPECT_FALSE(cost_to_reach({{"C", std::nullopt, 50}}, 1.0));
}

TEST(CostToReach, TakesTheFirstCrossingByCost) {
  // Error falls, then rises again (round-off): the first crossing counts.
  const std::vector<WorkPoint> p = {{"D", 1e-2, 100}, {"D", 1e-4, 1000}, {"D", 1e-3, 10000}};
  EXPECT_NEAR(cost_to_reach(p, 1e-3)->cost, std::pow(10.0, 2.5), 1e-9);
}

TEST(CheapestForTarget, PicksTheLowestCostAcrossSolvers) {
  std::vector<WorkPoint> rows = a;
  rows.push_back({"E", 1e-5, 200});  // reaches 1e-3 at its first point: <= 200 < 316
  rows.push_back({"F", 1e-1, 10});   // never reaches 1e-3
  const auto c = cheapest_for_target(rows, 1e-3);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->solver, "E");
  EXPECT_EQ(c->cost, 200);
  const auto looser = cheapest_for_target(rows, 0.5);  // F at 10 f
  ASSERT_TRUE(looser);
  EXPECT_EQ(looser->solver, "F");
  EXPECT_FALSE(cheapest_for_target(rows, 1e-9));
}

TEST(WorkPoints, ReadsTheTableAndRaisesErrorsBelowTheTruthFloor) {
  CsvTable t;
  t.header = {"solver", "error", "f_evals", "reference_error_bar", "below_truth_floor"};
  t.rows = {{"G", "1e-3", "100", "1e-12", "0"},
            {"G", "1e-12", "1000", "1e-12", "1"},
            {"G", "NA", "10", "1e-12", "0"}};
  EXPECT_DOUBLE_EQ(truth_floor(t), 1e-10);
  const auto p = work_points(t);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(*p[0].error, 1e-3);
  EXPECT_DOUBLE_EQ(*p[1].error, 1e-10);  // raised to 100 x the bar
  EXPECT_FALSE(p[2].error);
  EXPECT_DOUBLE_EQ(p[2].cost, 10);
}

TEST(FormatCost, RoundsToThreeDigitsAndMarksBounds) {
  EXPECT_EQ(format_cost({"", 12345, false}), "12300");
  EXPECT_EQ(format_cost({"", 316.23, false}), "316");
  EXPECT_EQ(format_cost({"", 200, true}), "<= 200");
}

}  // namespace
}  // namespace solverlab
