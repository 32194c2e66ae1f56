// Declared against observed order, the flag and its generated reason
// (experiments/metrics/order_note.h), on error columns whose slopes are known by
// construction; and the convergence figure and report summary that show them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "experiments/experiment.h"
#include "experiments/metrics/order_note.h"
#include "experiments/metrics/order_window.h"
#include "reports/summary.h"
#include "support/format.h"

namespace solverlab {
namespace {

// Errors error(h) at eight dts from 4e-3 down by halves, fitted like converge() does.
template <class F>
Convergence sweep(int declared, F error) {
  Convergence c;
  c.declared_order = declared;
  for (int k = 0; k < 8; ++k) {
    c.dts.push_back(4e-3 * std::pow(0.5, k));
    c.errors.push_back(error(c.dts.back()));
  }
  const OrderWindow w = order_window({c.dts, c.errors, declared, 0, 1e-6, 1});
  c.order = w.order;
  for (size_t i = 0; i < c.dts.size(); ++i)
    if (w.in_window[i]) {
      c.window_dt_max = c.window_dt_max ? std::max(*c.window_dt_max, c.dts[i]) : c.dts[i];
      c.window_dt_min = c.window_dt_min ? std::min(*c.window_dt_min, c.dts[i]) : c.dts[i];
    }
  return c;
}

TEST(OrderNote, TheFlagFlipsWithTheDeclaredOrder) {
  const auto h2 = [](double h) { return 3 * h * h; };
  EXPECT_EQ(order_note(sweep(2, h2)), "");
  EXPECT_EQ(order_note(sweep(1, h2)).rfind("declared 1, observed 2.00: ", 0), 0u) << order_note(sweep(1, h2));
}

TEST(OrderNote, TheFlagFlipsAtTheTolerance) {
  EXPECT_EQ(order_note(sweep(1, [](double h) { return std::pow(h, 1.14); })), "");
  EXPECT_NE(order_note(sweep(1, [](double h) { return std::pow(h, 1.16); })), "");
  EXPECT_NE(order_note(sweep(1, [](double h) { return std::pow(h, 0.84); })), "");
}

// Over whole periods of a closed orbit a first-order method can show order 2.
TEST(OrderNote, AWholeNumberOfPeriodsIsNamed) {
  Convergence c = sweep(1, [](double h) { return h * h; });
  c.horizon_periods = 1;
  EXPECT_EQ(order_note(c), "declared 1, observed 2.00: full-period cancellation (T is 1 whole "
                           "period, over which the leading error term can cancel)");
  c.horizon_periods = 1.5;
  EXPECT_EQ(order_note(c).find("full-period"), std::string::npos) << order_note(c);
  EXPECT_NE(order_note(c).find("no cause found"), std::string::npos) << order_note(c);
}

// e = h + 1e3 h^2: second order at the coarse steps, first at the fine ones (h < 1e-3).
TEST(OrderNote, APreAsymptoticSlopeIsNamed) {
  const Convergence c = sweep(1, [](double h) { return h + 1e3 * h * h; });
  ASSERT_TRUE(c.order);
  EXPECT_GT(*c.order, 1.15);
  // The finest pair: log((h + 1e3 h^2) / (h/2 + 250 h^2)) / log 2 at h = 6.25e-5.
  const double h = 4e-3 * std::pow(0.5, 6);
  const double slope = std::log((h + 1e3 * h * h) / (h / 2 + 250 * h * h)) / std::log(2.0);
  EXPECT_NE(order_note(c).find("pre-asymptotic range (the slope over the two finest steps is " +
                               format_order(slope)), std::string::npos) << order_note(c);
}

// A convergence table of two rows per solver, as the experiment writes it.
Tables kepler_table() {
  CsvTable t;
  t.name = "convergence-kepler";
  t.header = {"scene", "solver", "family", "declared_order", "dt", "error", "f_evals",
              "fitted_order", "in_window", "roundoff", "reference_error_bar", "truth",
              "order_flag", "order_note", "slope_dropped"};
  const std::string note = "declared 1, observed 2.00: full-period cancellation (T is 1 whole period)";
  for (const char* dt : {"0.01", "0.005"}) {
    t.rows.push_back({"kepler", "rk4", "hand-written", "4", dt, "1e-8", "100", "4.0196", "1", "0", "0", "exact", "0", "", "0"});
    t.rows.push_back({"kepler", "symplectic-euler", "hand-written", "1", dt, "1e-4", "100", "1.9996", "1", "0", "0", "exact", "1", note, "0"});
  }
  return {{t.name, t}};
}

TEST(OrderNote, LegendsRoundOrdersAsTheSummaryDoesAndNameTheDeclaredOne) {
  const auto figures = find_experiment("convergence").figures(kepler_table());
  ASSERT_FALSE(figures.empty());
  std::vector<std::string> legend;
  for (const auto& panel : figures.front().panels)
    for (const auto& series : panel.series) legend.push_back(series.title);
  EXPECT_NE(std::find(legend.begin(), legend.end(), "rk4 (p = 4.02)"), legend.end()) << ::testing::PrintToString(legend);
  EXPECT_NE(std::find(legend.begin(), legend.end(), "symplectic-euler (p = 2.00, declared 1)"), legend.end())
      << ::testing::PrintToString(legend);
}

TEST(OrderNote, TheSummaryShowsDeclaredBesideObservedWithTheReason) {
  const auto tables = summary_tables(kepler_table());
  ASSERT_EQ(tables.size(), 1u);
  const ReportTable& t = tables.front();
  for (const char* name : {"declared order", "observed order", "order note"})
    ASSERT_NE(std::find(t.header.begin(), t.header.end(), name), t.header.end())
        << "no column '" << name << "' in " << testing::PrintToString(t.header);
  const auto col = [&](const std::string& name) {
    return size_t(std::find(t.header.begin(), t.header.end(), name) - t.header.begin());
  };
  ASSERT_EQ(t.rows.size(), 2u);
  const CsvRow &rk4 = t.rows[0], &euler = t.rows[1];
  EXPECT_EQ(rk4[col("declared order")], "4");
  EXPECT_EQ(rk4[col("observed order")], "4.02");
  EXPECT_EQ(rk4[col("order note")], "-");
  EXPECT_EQ(euler[col("declared order")], "1");
  EXPECT_EQ(euler[col("observed order")], "2.00 (!)");
  EXPECT_EQ(euler[col("order note")], "declared 1, observed 2.00: full-period cancellation (T is 1 whole period)");
}

}  // namespace
}  // namespace solverlab
