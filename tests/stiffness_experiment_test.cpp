// The stiffness experiment's crossover (experiments/stiffness_experiment.h) on costs worked out
// by hand. Explicit cost 10 sqrt(K) (a stability-limited step ~ 1/omega_max ~ K^(-1/2)) against
// an implicit cost of 1000 at every K: they are equal at 10 sqrt(K) = 1000, K = 1e4, and the
// log-log interpolation between K = 1e3 and 1e5 is exact for a power law, so it finds 1e4.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>

#include "experiments/solver_groups.h"
#include "experiments/stiffness_experiment.h"
#include "reports/figure_style.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "suite_case.h"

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

// L-stability on the stiff rope, the experiment's own cases: implicit Euler, R(z) = 1/(1 - z),
// |R| -> 0 as z -> -inf, damps the fast modes to the slow motion's g dt^2 floor; implicit
// midpoint, R(z) = (1 + z/2)/(1 - z/2), |R| -> 1, keeps them ringing. R written here, not read
// from the solvers' declarations, and the caption's verdicts are the table's.
TEST(LStability, ImplicitEulerDampsTheFastModesAndImplicitMidpointKeepsThemRinging) {
  const std::complex<double> z(-1e12, 0);
  const std::map<std::string, double> r_at_infinity = {{"implicit-euler", std::abs(1.0 / (1.0 - z))},
                                                       {"implicit-midpoint", std::abs((1.0 + z / 2.0) / (1.0 - z / 2.0))}};
  CsvTable t{"l-stability-rope-chain-stiff", {}, {}};
  for (const auto& [solver, r] : r_at_infinity) {
    for (const auto& c : find_experiment("stiffness").cases(SuiteConfig{true}))
      if (c.id == "l-stability/rope-chain-stiff/" + solver) {
        t.header = c.header;
        for (auto& row : c.run()) t.rows.push_back(row);
      }
  }
  const auto ringing = ringing_of(t);
  ASSERT_EQ(ringing.size(), 2u);
  for (const auto& r : ringing) {
    const double theory = r_at_infinity.at(r.solver);
    EXPECT_NEAR(r.r_at_infinity, theory, 1e-9) << r.solver;
    EXPECT_TRUE(r.failure.empty()) << r.solver << ": " << r.failure;
    EXPECT_EQ(ringing_verdict(r), theory < 0.5 ? "damps the fast modes" : "keeps them ringing") << r.solver;
  }
  const auto figures = find_experiment("stiffness").figures({{t.name, t}});
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_NE(figures[0].caption.find("implicit-euler (|R(-inf)| = 1e-12) damps the fast modes"), std::string::npos)
      << figures[0].caption;
  EXPECT_NE(figures[0].caption.find("implicit-midpoint (|R(-inf)| = 1) keeps them ringing"), std::string::npos)
      << figures[0].caption;
}

// The cost figure, a panel per family group (experiments/solver_groups.h), from a table of every
// registered solver: explicit cost 10 sqrt(K), implicit 100 at K = 10 and 1e3, so that they
// cross where 10 sqrt(K) = 100, K = 100 (the log-log interpolation is exact for power laws);
// one solver misses the target everywhere and is not drawn.
TEST(StiffnessFigure, APanelPerFamilyGroupAtMostEightCurvesAndTheCrossoverMarkedInEach) {
  const Case* first = nullptr;
  const auto cases = find_experiment("stiffness").cases(SuiteConfig{true});
  for (const auto& c : cases)
    if (c.id.rfind("stiffness/", 0) == 0) first = &c;
  ASSERT_TRUE(first);
  CsvTable t{first->table, first->header, {}};
  const auto field = [&](CsvRow& row, const std::string& column, const std::string& value) {
    row[size_t(t.column(column))] = value;
  };
  std::vector<std::string> solvers;
  for (const auto& e : solver_registry()) solvers.push_back(e.name);
  const std::string missed = solvers.back();
  for (const auto& solver : solvers)
    for (double k : {10.0, 1e3}) {
      CsvRow row(t.header.size(), "");
      const bool implicit = find_solver(solver).properties.implicit;
      field(row, "scene", "rope-chain");
      field(row, "value", format_number(k));
      field(row, "solver", solver);
      field(row, "family", find_solver(solver).family);
      field(row, "implicit", implicit ? "1" : "0");
      field(row, "met", solver == missed ? "0" : "1");
      field(row, "rhs_evals", format_number(implicit ? 100 : 10 * std::sqrt(k)));
      field(row, "wall_seconds_median", format_number(implicit ? 1e-3 : 1e-4 * std::sqrt(k)));
      field(row, "parameter", "stiffness");
      t.rows.push_back(row);
    }
  const auto figures = find_experiment("stiffness").figures({{t.name, t}});
  ASSERT_EQ(figures.size(), 2u);  // f-evaluations, wall time
  std::vector<std::string> drawn(solvers.begin(), solvers.end() - 1);
  const auto groups = family_groups(drawn, max_curves_per_panel - 1);  // room for the crossover line
  for (const auto& f : figures) {
    EXPECT_EQ(style_problems(f), std::vector<std::string>{}) << f.name;
    ASSERT_EQ(f.panels.size(), groups.size()) << f.name;
    for (size_t i = 0; i < groups.size(); ++i) {
      const Panel& p = f.panels[i];
      EXPECT_EQ(p.title, groups[i].title);
      EXPECT_LT(p.series.size(), max_curves_per_panel) << p.title;
      ASSERT_EQ(p.series.size(), groups[i].solvers.size()) << p.title;
      for (size_t k = 0; k < p.series.size(); ++k) {
        EXPECT_EQ(p.series[k].title, groups[i].solvers[k]);
        EXPECT_NE(p.series[k].title, missed);
      }
      ASSERT_EQ(p.lines.size(), 1u) << p.title;
      EXPECT_TRUE(p.lines[0].vertical);
      EXPECT_NEAR(p.lines[0].at, 100, 1e-6);
      // Every panel on one y range, holding every cost drawn: [10^floor, 10^ceil] of the costs.
      const bool wall = f.name.ends_with("-wall");
      EXPECT_EQ(*p.y.min, wall ? 1e-4 : 10) << f.name;
      EXPECT_EQ(*p.y.max, wall ? 1e-2 : 1e3) << f.name;
    }
  }
}

// The verdict's rule, both ways: within 2 x the floor over the second half damps, above rings.
TEST(LStability, TheVerdictFlipsAtTheMarginOverTheFloor) {
  Ringing r{"x", 1e-3, 1.9e-5, 1e-5};
  EXPECT_EQ(ringing_verdict(r), "damps the fast modes");
  r.late = 2.1e-5;
  EXPECT_EQ(ringing_verdict(r), "keeps them ringing");
}

}  // namespace
}  // namespace solverlab
