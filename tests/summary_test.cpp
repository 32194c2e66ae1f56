// The report's summary tables. Each caption describes exactly the
// columns its table shows (no paragraph about columns that are not there); a solver that
// never reaches the cost target shows the best error it did reach; a run of the stability
// experiment alone still has a summary. Built from small tables written here, in the
// columns the experiments write.
#include <gtest/gtest.h>

#include <algorithm>

#include "reports/summary.h"

namespace solverlab {
namespace {

CsvTable table(const std::string& name, CsvRow header, std::vector<CsvRow> rows) {
  CsvTable t;
  t.name = name;
  t.header = std::move(header);
  t.rows = std::move(rows);
  return t;
}

CsvTable convergence() {
  return table("convergence-harmonic",
               {"scene", "solver", "family", "declared_order", "dt", "error", "f_evals", "fitted_order",
                "in_window", "roundoff", "reference_error_bar", "truth", "order_flag", "order_note"},
               {{"harmonic", "rk4", "hand-written", "4", "0.01", "1e-9", "4000", "4.0196", "1", "0", "0", "exact", "0", ""}});
}

// Work precision for rk4 (reaches 1e-6) and euler (best error 2.5e-4: never reaches it).
CsvTable work_precision() {
  return table("work-precision-harmonic", {"scene", "solver", "family", "dt", "error", "f_evals"},
               {{"harmonic", "rk4", "hand-written", "0.1", "1e-5", "400"},
                {"harmonic", "rk4", "hand-written", "0.01", "1e-9", "4000"},
                {"harmonic", "euler", "hand-written", "0.01", "5e-3", "1000"},
                {"harmonic", "euler", "hand-written", "0.001", "2.5e-4", "10000"}});
}

// The caption names a column (in quotes) exactly when the table has it.
void expect_caption_matches_columns(const ReportTable& t) {
  for (const char* column : {"declared order", "observed order", "order note", "max energy error",
                             "largest stable omega dt", "f-evals to 1e-6"}) {
    const bool shown = std::find(t.header.begin(), t.header.end(), column) != t.header.end();
    const bool described = t.caption.find("\"" + std::string(column) + "\"") != std::string::npos;
    EXPECT_EQ(shown, described) << column << " | " << t.caption;
  }
}

TEST(Summary, CaptionDescribesTheColumnsShownAndNoOthers) {
  const auto only_orders = summary_tables({{"convergence-harmonic", convergence()}});
  ASSERT_EQ(only_orders.size(), 1u);
  expect_caption_matches_columns(only_orders[0]);
  EXPECT_EQ(only_orders[0].caption.find("f-evaluations"), std::string::npos) << only_orders[0].caption;
  // With work-precision data the cost column appears, and the caption with it.
  const auto with_cost = summary_tables({{"convergence-harmonic", convergence()},
                                         {"work-precision-harmonic", work_precision()}});
  ASSERT_EQ(with_cost.size(), 1u);
  expect_caption_matches_columns(with_cost[0]);
  EXPECT_NE(with_cost[0].caption.find("\"f-evals to 1e-6\""), std::string::npos);
}

TEST(Summary, ASolverThatNeverReachesTheTargetShowsItsBestError) {
  const auto tables = summary_tables({{"work-precision-harmonic", work_precision()}});
  ASSERT_EQ(tables.size(), 1u);
  const auto& t = tables[0];
  const auto column = std::find(t.header.begin(), t.header.end(), "f-evals to 1e-6") - t.header.begin();
  ASSERT_LT(size_t(column), t.header.size());
  for (const auto& row : t.rows) {
    const std::string& cell = row[size_t(column)];
    if (row[0] == "euler") {
      EXPECT_EQ(cell, "not reached (best 0.00025)");  // min(5e-3, 2.5e-4) to 2 digits
    } else {
      EXPECT_EQ(cell.find("not reached"), std::string::npos) << row[0] << ": " << cell;
    }
  }
}

// One number per scene, solver and target: where the guide experiment searched rk4 to 1e-6 on
// the scene, the summary shows that search's f-evaluations (656, not the sweep's interpolation),
// and says so; euler's search missed, with its closest error. Without it, the sweep's number.
TEST(Summary, TheCostTo1e6IsTheGuidesSearchWhereItRan) {
  const CsvRow header = {"scene", "solver", "metric", "target", "met", "error", "f_evals", "pruned"};
  const CsvTable guide = table("guide-harmonic", header,
                               {{"harmonic", "rk4", "final_error", "1e-06", "1", "9.97e-07", "656", ""},
                                {"harmonic", "euler", "final_error", "1e-06", "0", "3.1e-04", "131072", ""},
                                {"harmonic", "rk4", "final_error", "0.001", "1", "9e-4", "120", ""}});
  auto cell_of = [](const ReportTable& t, const std::string& solver) {
    const auto column = size_t(std::find(t.header.begin(), t.header.end(), "f-evals to 1e-6") - t.header.begin());
    for (const auto& row : t.rows)
      if (row[0] == solver) return row.at(column);
    return std::string("no row");
  };
  const auto with_guide = summary_tables({{"work-precision-harmonic", work_precision()}, {guide.name, guide}});
  ASSERT_EQ(with_guide.size(), 1u);
  EXPECT_EQ(cell_of(with_guide[0], "rk4"), "656");
  EXPECT_EQ(cell_of(with_guide[0], "euler"), "not reached (closest 0.00031)");
  EXPECT_NE(with_guide[0].caption.find("cheapest search"), std::string::npos) << with_guide[0].caption;
  const auto without = summary_tables({{"work-precision-harmonic", work_precision()}});
  EXPECT_NE(cell_of(without[0], "rk4"), "656");
  EXPECT_EQ(without[0].caption.find("cheapest search"), std::string::npos);
}

TEST(Summary, TheStabilityExperimentAloneHasASummary) {
  CsvRow header = {"scene", "solver", "omega_max_dt", "limit_above_search", "bounded_by_failure", "no_interval"};
  const auto tables = summary_tables({{"stability-harmonic",
                                       table("stability-harmonic", header,
                                             {{"harmonic", "rk4", "2.8284", "0", "0", "0"},
                                              {"harmonic", "euler", "0", "0", "0", "1"}})}});
  ASSERT_EQ(tables.size(), 1u);
  expect_caption_matches_columns(tables[0]);
  ASSERT_EQ(tables[0].rows.size(), 2u);
  EXPECT_EQ(tables[0].rows[0], (CsvRow{"rk4", "2.83"}));
  EXPECT_EQ(tables[0].rows[1], (CsvRow{"euler", "no interval"}));
}

}  // namespace
}  // namespace solverlab
