// A claim's figure as data (experiments/claims_experiment.cpp): one panel with the axes the
// claim declares (ClaimPlot), a curve per series of its evidence in the series' order; a
// series naming one solver drawn in that solver's look, unless another series names the same
// solver (two curves of one look would read as one): then each takes a palette slot.
#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/claims/claim.h"
#include "experiments/experiment.h"
#include "reports/figure_style.h"
#include "solvers/registry.h"

namespace solverlab {
namespace {

const Claim& plotted_claim() {
  for (const auto& c : claim_registry())
    if (!c.plot.xlabel.empty()) return c;
  throw std::logic_error("no claim has a plot");
}

CsvTable evidence(const Claim& c, const std::vector<std::string>& series) {
  CsvTable t{"claims-evidence", {"id", "series", "x", "y"}, {}};
  for (const auto& s : series)
    for (int i = 1; i <= 3; ++i) t.rows.push_back({c.id, s, std::to_string(i), std::to_string(i * i)});
  t.rows.push_back({"another-claim", "not drawn", "1", "1"});
  return t;
}

TEST(ClaimFigure, OnePanelWithTheClaimsAxesAndACurvePerSeries) {
  const Claim& c = plotted_claim();
  const CsvTable t = evidence(c, {"rk4 dt=0.1", "rk4 dt=0.01", "kepler midpoint", "theory"});
  const auto figures = find_experiment("claims").figures({{t.name, t}});
  ASSERT_EQ(figures.size(), 1u);
  const Figure& f = figures[0];
  EXPECT_EQ(style_problems(f), std::vector<std::string>{});
  EXPECT_EQ(f.name, "claim-" + c.id);
  ASSERT_EQ(f.panels.size(), 1u);
  const Panel& p = f.panels[0];
  EXPECT_EQ(p.x.label, c.plot.xlabel);
  EXPECT_EQ(p.y.label, c.plot.ylabel);
  EXPECT_EQ(p.x.scale, c.plot.logx ? Scale::log : Scale::linear);
  EXPECT_EQ(p.y.scale, c.plot.logy ? Scale::log : Scale::linear);
  EXPECT_NE(p.key, KeyPlace::none);
  ASSERT_EQ(p.series.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p.series[i].title, t.rows[i * 3][1]);
    ASSERT_EQ(p.series[i].where.size(), 2u);
    EXPECT_EQ(p.series[i].where[0].column, "id");
    EXPECT_EQ(p.series[i].where[0].equals, c.id);
    EXPECT_EQ(p.series[i].where[1].equals, t.rows[i * 3][1]);
    EXPECT_EQ(p.series[i].x, "x");
    EXPECT_EQ(p.series[i].y, "y");
  }
  // Two series of rk4 and theory: palette slots 0, 1, 2 in order, skipping the slot of
  // midpoint's place in the registry (its look); midpoint alone: its own look.
  const auto& registry = solver_registry();
  const int midpoint = int(std::find_if(registry.begin(), registry.end(),
                                        [](const SolverEntry& e) { return e.name == "midpoint"; }) - registry.begin());
  std::vector<int> slots;
  for (int s = 0; slots.size() < 3; ++s)
    if (s != midpoint) slots.push_back(s);
  EXPECT_EQ(p.series[0].look.kind, LookKind::slot);
  EXPECT_EQ(p.series[0].look.slot, slots[0]);
  EXPECT_EQ(p.series[1].look.kind, LookKind::slot);
  EXPECT_EQ(p.series[1].look.slot, slots[1]);
  EXPECT_EQ(p.series[2].look.kind, LookKind::solver);
  EXPECT_EQ(p.series[2].look.solver, "midpoint");
  EXPECT_EQ(p.series[3].look.kind, LookKind::slot);
  EXPECT_EQ(p.series[3].look.slot, slots[2]);
}

// The flip: rk4 named by one series only takes rk4's look.
TEST(ClaimFigure, ASolverNamedByOneSeriesOnlyTakesItsLook) {
  const Claim& c = plotted_claim();
  const CsvTable t = evidence(c, {"rk4 dt=0.1", "theory"});
  const auto figures = find_experiment("claims").figures({{t.name, t}});
  ASSERT_EQ(figures.size(), 1u);
  const auto& series = figures[0].panels.at(0).series;
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].look.kind, LookKind::solver);
  EXPECT_EQ(series[0].look.solver, "rk4");
}

}  // namespace
}  // namespace solverlab
