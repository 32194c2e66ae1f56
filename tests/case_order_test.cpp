// The suite starts its cases longest first (experiments/suite.h): the order
// is the recorded cost's, descending, with unknown costs first and ties in listing order;
// the order cases actually start in on one thread is that order; and every case's cost
// is written to DIR/suite.timings.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "experiments/scene_uses.h"
#include "experiments/suite.h"
#include "problems/registry.h"
#include "tests/suite_helpers.h"

namespace solverlab {
ProblemEntry planar_pendulum_problem();  // examples/planar_pendulum/planar_pendulum.cpp
SceneUses planar_pendulum_uses();        // examples/planar_pendulum/planar_pendulum_uses.cpp

namespace {

// An experiment of cases "order/a", "order/b", ... that record the order they start in.
struct Recorder {
  std::mutex mutex;
  std::vector<std::string> started;
};

std::vector<Experiment> experiments_of(const std::vector<std::string>& names, Recorder& recorder) {
  Experiment e;
  e.name = "order";
  e.title = "order";
  e.cases = [names, &recorder](const SuiteConfig&) {
    std::vector<Case> all;
    for (const auto& n : names)
      all.push_back({"order/" + n, "order", {"name"}, [n, &recorder] {
                       std::lock_guard<std::mutex> lock(recorder.mutex);
                       recorder.started.push_back(n);
                       return std::vector<CsvRow>{{n}};
                     }});
    return all;
  };
  e.figures = [](const Tables&) { return std::vector<Figure>{}; };
  return {e};
}

CaseSeconds costs(const std::map<std::string, double>& by_name) {
  return [by_name](const std::string& id) -> std::optional<double> {
    const auto it = by_name.find(id.substr(id.find('/') + 1));
    if (it == by_name.end()) return std::nullopt;
    return it->second;
  };
}

std::vector<std::string> order_of(const std::vector<std::string>& names, const CaseSeconds& seconds) {
  Recorder unused;
  const auto experiments = experiments_of(names, unused);
  const auto listed = list_cases({}, {}, experiments);
  std::vector<const ListedCase*> cases;
  for (const auto& c : listed) cases.push_back(&c);
  std::vector<std::string> order;
  for (const auto* c : longest_first(cases, seconds)) order.push_back(c->item.id.substr(6));
  return order;
}

TEST(CaseOrder, LongestFirst) {
  EXPECT_EQ(order_of({"a", "b", "c", "d"}, costs({{"a", 0.1}, {"b", 5}, {"c", 0.01}, {"d", 2}})),
            (std::vector<std::string>{"b", "d", "a", "c"}));
}

TEST(CaseOrder, ReversedCostsReverseTheOrder) {
  EXPECT_EQ(order_of({"a", "b", "c", "d"}, costs({{"a", 2}, {"b", 0.01}, {"c", 5}, {"d", 0.1}})),
            (std::vector<std::string>{"c", "a", "d", "b"}));
}

TEST(CaseOrder, UnknownCostsComeFirstAndTiesKeepTheListingOrder) {
  EXPECT_EQ(order_of({"a", "b", "c", "d", "e"}, costs({{"a", 1}, {"c", 1}, {"e", 3}})),
            (std::vector<std::string>{"b", "d", "e", "a", "c"}));
  EXPECT_EQ(order_of({"a", "b", "c"}, {}), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(CaseOrder, TheSuiteStartsCasesInThatOrderAndRecordsEachCost) {
  Recorder recorder;
  const auto experiments = experiments_of({"a", "b", "c", "d"}, recorder);
  SuiteOptions o;
  o.experiments = &experiments;
  o.jobs = 1;
  o.quiet = true;
  o.out = testing::fresh_dir("case-order");
  o.case_seconds = costs({{"a", 0.1}, {"b", 5}, {"c", 0.01}, {"d", 2}});
  ASSERT_EQ(run_suite(o), 0);
  EXPECT_EQ(recorder.started, (std::vector<std::string>{"b", "d", "a", "c"}));
  // suite.timings: a header, then every case in listing order with two non-negative times.
  std::ifstream in(o.out + "/suite.timings");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "case\tcpu_seconds\twall_seconds");
  std::vector<std::string> ids;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t'), tab2 = line.rfind('\t');
    ASSERT_NE(tab, tab2) << line;
    ids.push_back(line.substr(0, tab));
    EXPECT_GE(std::stod(line.substr(tab + 1)), 0.0) << line;
    EXPECT_GE(std::stod(line.substr(tab2 + 1)), 0.0) << line;
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"order/a", "order/b", "order/c", "order/d"}));
}

// An unrecorded case (a scene or solver registered after the table was recorded) is ordered
// by an estimate: the median recorded cost of its own experiment's cases, so a new
// scene's cases run among their neighbours rather than all first.
TEST(CaseOrder, AnUnrecordedCaseCostsItsExperimentsMedian) {
  // Recorded a, b, c, d: median (1 + 2)/2 = 1.5, so the unrecorded e runs between d and a.
  const auto recorded = costs({{"a", 1}, {"b", 5}, {"c", 0.01}, {"d", 2}});
  Recorder unused;
  const auto experiments = experiments_of({"a", "b", "c", "d", "e"}, unused);
  const auto listed = list_cases({}, {}, experiments);
  std::vector<const ListedCase*> cases;
  for (const auto& c : listed) cases.push_back(&c);
  EXPECT_EQ(with_estimates(cases, recorded)("order/e"), 1.5);
  EXPECT_EQ(order_of({"a", "b", "c", "d", "e"}, with_estimates(cases, recorded)),
            (std::vector<std::string>{"b", "d", "e", "a", "c"}));
  // The estimate flips with its neighbours: a recorded at 3 makes the median (2 + 3)/2.
  const auto dearer = costs({{"a", 3}, {"b", 5}, {"c", 0.01}, {"d", 2}});
  EXPECT_EQ(order_of({"a", "b", "c", "d", "e"}, with_estimates(cases, dearer)),
            (std::vector<std::string>{"b", "a", "e", "d", "c"}));
  // Nothing recorded: no estimate, the listing order.
  EXPECT_FALSE(with_estimates(cases, {})("order/e"));
  EXPECT_FALSE(recorded_case_seconds("convergence/no-such-scene/rk4", false));
}

// Each experiment's unrecorded cases take its own median; an experiment none of whose cases
// is recorded takes the median of all recorded cases.
TEST(CaseOrder, EachExperimentsMedianAndTheOverallOneForAnUnrecordedExperiment) {
  Recorder unused;
  auto experiments = experiments_of({"a", "b", "c", "e"}, unused);
  auto other = experiments_of({"x", "y"}, unused);
  other[0].name = "other";
  auto none = experiments_of({"z"}, unused);
  none[0].name = "none";
  experiments.push_back(other[0]);
  experiments.push_back(none[0]);
  const auto listed = list_cases({}, {}, experiments);
  std::vector<const ListedCase*> cases;
  for (const auto& c : listed) cases.push_back(&c);
  // Recorded: a, b, c (experiment "order") and y ("other"); every case id reads order/NAME.
  const auto estimated = with_estimates(cases, costs({{"a", 1}, {"b", 4}, {"c", 10}, {"y", 100}}));
  EXPECT_EQ(estimated("order/e"), 4.0);    // the median of 1, 4, 10
  EXPECT_EQ(estimated("order/x"), 100.0);  // its experiment's only recorded case
  EXPECT_EQ(estimated("order/z"), 7.0);    // the median of 1, 4, 10, 100
}

// Whatever the registry holds, every case of the built-in suite has a cost at both sizes,
// recorded or estimated: registering a scene (the README's pendulum, registered by the
// scene tests too) never leaves its cases unordered or the ETA unweighed.
TEST(CaseOrder, EveryCaseOfTheBuiltInSuiteHasACostAfterASceneIsRegistered) {
  if (std::none_of(problem_registry().begin(), problem_registry().end(),
                   [](const auto& e) { return e.name == "planar-pendulum"; })) {
    register_problem(planar_pendulum_problem());
    register_suite_uses(planar_pendulum_uses());
  }
  for (const bool quick : {false, true}) {
    SuiteConfig config;
    config.quick = quick;
    const auto listed = list_cases(config, {});
    std::vector<const ListedCase*> cases;
    size_t recorded = 0, pendulum = 0;
    for (const auto& c : listed) {
      cases.push_back(&c);
      recorded += recorded_case_seconds(c.item.id, quick).has_value();
      pendulum += c.item.id.find("planar-pendulum") != std::string::npos;
    }
    ASSERT_GT(recorded, 0u) << "no case id of the suite is in experiments/case_seconds.inc";
    ASSERT_GT(pendulum, 0u);
    const auto seconds = with_estimates(cases, [quick](const std::string& id) { return recorded_case_seconds(id, quick); });
    for (const auto* c : cases) EXPECT_TRUE(seconds(c->item.id)) << c->item.id << ", quick " << quick;
  }
}

}  // namespace
}  // namespace solverlab
