// The suite starts its cases longest first (experiments/suite.h, issue 17 item 5): the order
// is the recorded cost's, descending, with unknown costs first and ties in listing order;
// the order cases actually start in on one thread is that order; and every case's cost
// is written to DIR/suite.timings.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "experiments/suite.h"
#include "tests/suite_helpers.h"

namespace solverlab {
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

// The recorded table is keyed by the built-in suite's case ids: most of today's cases must
// find their cost there, at both sizes, or the order silently falls back to the listing
// order. (A newly added case has none until the table is re-recorded:
// scripts/record-case-seconds.sh.)
TEST(CaseOrder, TheRecordedCostsCoverTheBuiltInSuite) {
  for (const bool quick : {false, true}) {
    SuiteConfig config;
    config.quick = quick;
    const auto listed = list_cases(config, {});
    size_t known = 0;
    for (const auto& c : listed) known += recorded_case_seconds(c.item.id, quick).has_value();
    EXPECT_GE(double(known), 0.9 * double(listed.size())) << known << " of " << listed.size() << ", quick " << quick;
  }
  EXPECT_FALSE(recorded_case_seconds("convergence/no-such-scene/rk4", false));
}

}  // namespace
}  // namespace solverlab
