// The trajectories experiment against exact solutions and theory:
//   harmonic x'' = -x (omega = 1) from (1, 0): the exact phase curve is the circle
//     x^2 + v^2 = 1; euler multiplies x^2 + v^2 by exactly 1 + h^2 a step, implicit euler
//     divides it by 1 + h^2 (their amplification factors 1 + i h and 1/(1 - i h));
//   kepler (mu = 1, e = 0.6, a = 1): the exact orbit is the ellipse (x + e)^2 + y^2/(1 - e^2) = 1;
//     velocity Verlet keeps a modified energy, so its orbit stays between pericentre
//     1 - e and apocentre 1 + e up to O(h^2);
//   phase error: Hairer, Lubich & Wanner, "Geometric Numerical Integration", I.2.3 and X.3:
//     linear growth (log-log slope 1) for symplectic methods, quadratic (slope 2) otherwise.
// And that what the figures state is what the table holds: the dt in the title, the time a
// run stopped, the fitted slopes in the legend; that every described series reads rows the
// table has; that each figure's lab link carries the settings it was drawn from.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <regex>

#include "experiments/experiment.h"
#include "reports/figure_style.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/line_fit.h"
#include "tests/suite_case.h"

namespace solverlab {
namespace {

CsvTable table_of(const std::string& name, const std::vector<CsvRow>& rows, const CsvRow& header) {
  CsvTable t;
  t.name = name;
  t.header = header;
  t.rows = rows;
  return t;
}

// Every quick case of one table of the experiment, assembled as the suite does.
CsvTable run_table(const std::string& table) {
  CsvTable t;
  t.name = table;
  for (const auto& c : find_experiment("trajectories").cases(SuiteConfig{true})) {
    if (c.table != table) continue;
    t.header = c.header;
    for (auto& row : c.run()) t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<Figure> figures_of(const CsvTable& t) {
  return find_experiment("trajectories").figures(Tables{{t.name, t}});
}

CsvTable case_table(const std::string& table, const std::string& series) {
  for (const auto& c : find_experiment("trajectories").cases(SuiteConfig{true}))
    if (c.id == "trajectories/" + table + "/" + series) return table_of(table, c.run(), c.header);
  ADD_FAILURE() << "no case " << table << "/" << series;
  return {};
}

TEST(TrajectoriesExperiment, HarmonicExactCurveIsTheUnitCircle) {
  const CsvTable t = case_table("phase-harmonic", "exact");
  ASSERT_GT(t.rows.size(), 70u);
  for (const auto& r : t.records())
    EXPECT_NEAR(r.number("x") * r.number("x") + r.number("v") * r.number("v"), 1, 1e-12) << "t = " << r.text("t");
}

TEST(TrajectoriesExperiment, HarmonicEulerAndImplicitEulerChangeTheRadiusExactly) {
  for (const std::string solver : {"euler", "implicit-euler"}) {
    const CsvTable t = case_table("phase-harmonic", solver);
    ASSERT_GT(t.rows.size(), 70u) << solver;
    for (const auto& r : t.records()) {
      const double h = r.number("dt"), n = std::round(r.number("t") / h);
      const double theory = std::pow(1 + h * h, solver == "euler" ? n : -n);
      const double r2 = r.number("x") * r.number("x") + r.number("v") * r.number("v");
      EXPECT_NEAR(r2 / theory, 1, solver == "euler" ? 1e-12 : 1e-8) << solver << " step " << n;
      EXPECT_NEAR(r.number("x_ref"), std::cos(r.number("t")), 1e-12);  // the exact solution beside it
    }
  }
}

TEST(TrajectoriesExperiment, KeplerExactRowsLieOnTheEllipse) {
  const double e = 0.6;
  for (const std::string series : {"exact", "rk4"}) {
    const CsvTable t = case_table("trajectory-kepler", series);
    ASSERT_GT(t.rows.size(), 100u);
    for (const auto& r : t.records()) {
      const double x = r.number("x_ref"), y = r.number("y_ref");
      EXPECT_NEAR((x + e) * (x + e) + y * y / (1 - e * e), 1, 1e-9) << series << " t = " << r.text("t");
    }
  }
}

TEST(TrajectoriesExperiment, VelocityVerletOrbitStaysBetweenPericentreAndApocentre) {
  const CsvTable t = case_table("trajectory-kepler", "velocity-verlet");
  double r_min = INFINITY, r_max = 0;
  for (const auto& r : t.records()) {
    const double d = std::hypot(r.number("x"), r.number("y"));
    r_min = std::min(r_min, d), r_max = std::max(r_max, d);
  }
  // (w h)^2 at pericentre is 0.031 for 200 steps an orbit: a few per cent.
  EXPECT_NEAR(r_min, 0.4, 0.4 * 0.05);
  EXPECT_NEAR(r_max, 1.6, 1.6 * 0.05);
  EXPECT_TRUE(t.rows.back().back() == missing_value) << "velocity-verlet stopped";
}

// Implicit Euler loses energy until the moon falls in and Newton fails: the rows stop there,
// the last one says why and when, and the figure says it with that time.
TEST(TrajectoriesExperiment, ARunThatStopsIsDrawnUntilItStopsWithTheTime) {
  const CsvTable t = run_table("trajectory-kepler");
  double stopped = NAN, last_t = 0;
  for (const auto& r : t.records())
    if (r.text("solver") == "implicit-euler") {
      last_t = r.number("t");
      if (!r.text("failure").empty()) stopped = r.number("failure_time");
    }
  ASSERT_TRUE(std::isfinite(stopped)) << "implicit-euler did not stop on kepler at dt = 2π/200";
  EXPECT_LT(last_t, stopped);
  EXPECT_GT(last_t, stopped - 2 * std::numbers::pi / 200 * 1.0001);  // its last finite step
  const auto figures = figures_of(t);
  ASSERT_EQ(figures.size(), 1u);
  const std::string when = "t = " + format_significant(stopped, 3);
  const Panel* panel = nullptr;
  for (const auto& p : figures[0].panels)
    if (p.title.rfind("implicit-euler", 0) == 0) panel = &p;
  ASSERT_NE(panel, nullptr) << "no implicit-euler panel";
  EXPECT_EQ(panel->title, "implicit-euler (stopped at " + when + ")");
  // The black dot: at the run's last row.
  const Series& dot = panel->series.back();
  EXPECT_EQ(dot.look.kind, LookKind::highlight);
  ASSERT_EQ(dot.points.size(), 1u);
  for (const auto& r : t.records())
    if (r.text("solver") == "implicit-euler" && !r.text("failure").empty()) {
      EXPECT_EQ(dot.points[0][0], r.number("x"));
      EXPECT_EQ(dot.points[0][1], r.number("y"));
    }
  EXPECT_NE(figures[0].caption.find("implicit-euler at " + when), std::string::npos) << figures[0].caption;
}

// The title says the dt, and it is the table's.
TEST(TrajectoriesExperiment, TitlesSayTheTablesStepSize) {
  const std::vector<std::pair<std::string, int>> scenes = {{"trajectory-kepler", 200}, {"phase-harmonic", 20}};
  for (const auto& [name, steps] : scenes) {
    const CsvTable t = run_table(name);
    ASSERT_FALSE(t.rows.empty());
    EXPECT_NEAR(t.row(0).number("dt"), 2 * std::numbers::pi / steps, 1e-15);
    const auto figures = figures_of(t);
    ASSERT_EQ(figures.size(), 1u);
    // Both periods are 2 pi (omega = 1, mu = 1): the title counts steps a period.
    EXPECT_NE(figures[0].title.find("dt = period/" + std::to_string(steps)), std::string::npos) << figures[0].title;
  }
  const CsvTable spring = run_table("phase-spring-pendulum");
  EXPECT_EQ(spring.row(0).text("dt"), "0.05");
  EXPECT_NE(figures_of(spring)[0].title.find("dt = 0.05 s"), std::string::npos);
}

// Least squares of log10 |phase error| on log10 orbit over the last decade, computed here.
double fitted_slope(const CsvTable& t, const std::string& solver) {
  double orbits = 0;
  for (const auto& r : t.records()) orbits = std::max(orbits, r.number("orbit"));
  LineFit fit;
  for (const auto& r : t.records())
    if (r.text("solver") == solver && r.number("orbit") >= orbits / 10)
      fit.add(std::log10(r.number("orbit")), std::log10(std::abs(r.number("phase_error"))));
  return fit.slope();
}

// The solvers are the experiment's choice (the first registered of each order and kind): the
// test reads them from the table and their declared properties, so registering another
// symplectic method of the same order changes nothing here.
TEST(TrajectoriesExperiment, PhaseErrorGrowsLinearlyWhenSymplecticAndQuadraticallyOtherwise) {
  const CsvTable t = run_table("phase-error-kepler");
  const auto figures = figures_of(t);
  ASSERT_EQ(figures.size(), 1u);
  ASSERT_EQ(figures[0].panels.size(), 1u);
  std::map<int, std::vector<bool>> kinds;  // per order: symplectic or not, for each solver
  for (const auto& solver : distinct(t, "solver")) {
    const SolverProperties& p = find_solver(solver).properties;
    kinds[make_solver(solver)->order()].push_back(p.symplectic);
    const double slope = p.symplectic ? 1 : 2;
    const double fitted = fitted_slope(t, solver);
    // Symplectic: exactly linear once the modified frequency is set; non-symplectic: a linear
    // part from the frequency error remains beside the quadratic drift over 10^2..10^3 orbits.
    EXPECT_NEAR(fitted, slope, slope == 1 ? 0.05 : 0.25) << solver;
    bool in_legend = false;
    for (const auto& s : figures[0].panels[0].series)
      in_legend = in_legend || (s.title.rfind(solver + " (dt = 2π/", 0) == 0 &&
                                s.title.ends_with("): slope " + format_significant(fitted, 3)));
    EXPECT_TRUE(in_legend) << solver << " " << fitted << " not in the legend";
    EXPECT_NE(figures[0].caption.find(solver + " " + format_significant(fitted, 3)), std::string::npos)
        << figures[0].caption;
  }
  // A symplectic and a non-symplectic method of each order the scene declares (2 and 4).
  EXPECT_EQ(kinds.size(), 2u);
  for (const auto& [order, symplectic] : kinds)
    EXPECT_EQ(std::vector<bool>(symplectic.begin(), symplectic.end()), (std::vector<bool>{true, false})) << order;
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// Euler blows up on the rope at dt = 0.002 (w dt = 0.4 for the highest mode, where Euler
// gains (1 + (w dt)^2) a step): its chains stop before that time, the last row says when,
// and so does its panel. Every chain starts straight along +x at the rest spacing L/n = 0.1.
TEST(TrajectoriesExperiment, RopeSnapshotsStopAtTheBlowUpAndStartStraight) {
  const CsvTable t = run_table("snapshots-rope-chain");
  double stopped = NAN, last_t = 0;
  for (const auto& r : t.records()) {
    if (r.number("instant") == 0 && r.number("mass") >= 0) {
      EXPECT_NEAR(r.number("x"), 0.1 * r.number("mass"), 1e-12) << r.text("solver");
      EXPECT_EQ(r.number("y"), 0) << r.text("solver");
    }
    if (r.text("solver") != "euler") continue;
    last_t = r.number("t");
    if (!r.text("failure").empty()) stopped = r.number("failure_time");
  }
  ASSERT_TRUE(std::isfinite(stopped)) << "euler did not blow up on the rope";
  EXPECT_LE(last_t, stopped);
  const auto figures = figures_of(t);
  ASSERT_EQ(figures.size(), 1u);
  bool said = false;
  for (const auto& p : figures[0].panels) said = said || p.title == "euler (stopped at t = " + format_significant(stopped, 3) + ")";
  EXPECT_TRUE(said) << "no panel says when euler stopped";
  EXPECT_NE(figures[0].caption.find("euler at t = " + format_significant(stopped, 3)), std::string::npos)
      << figures[0].caption;
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// Apex heights (trajectory-bouncing-ball): with event contacts rk4 (exact on a parabola) bounces
// at the crossing, so each flight's sampled top is the exact apex h e^(2k) less at most what
// sampling every dt misses, g dt^2 / 8. The caption's per-solver numbers are the table's.
TEST(TrajectoriesExperiment, ApexHeightsFollowTheLawWithEventContactsAndTheCaptionSaysSo) {
  const CsvTable t = run_table("trajectory-bouncing-ball");
  ASSERT_FALSE(t.rows.empty());
  const double g = 9.81;
  int checked = 0;
  for (const auto& r : t.records()) {
    if (r.text("solver") != "rk4" || r.text("contact") != "event" || r.number("k") > 5) continue;
    const double dt = r.number("dt");
    EXPECT_LE(r.number("apex"), r.number("apex_exact") + 1e-9) << r.text("k");
    EXPECT_GE(r.number("apex"), r.number("apex_exact") - g * dt * dt / 8 - 1e-9) << r.text("k");
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  const auto figures = figures_of(t);
  ASSERT_EQ(figures.size(), 1u);
  for (const std::string contact : {"course", "event"}) {
    int flights = 0;
    double worst = 0;
    for (const auto& r : t.records())
      if (r.text("solver") == "rk4" && r.text("contact") == contact && r.text("k") != "0") {
        ++flights;
        if (r.number("k") <= 5) worst = std::max(worst, std::abs(r.number("apex") / r.number("apex_exact") - 1));
      }
    const std::string said = contact + " " + std::to_string(flights) + " flights, " + format_significant(100 * worst, 2) + " %";
    EXPECT_NE(figures[0].caption.find(said), std::string::npos) << said << " not in: " << figures[0].caption;
  }
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// The exact phase curve of x'' = -x is the unit circle, drawn as a polygon through its rows: at
// 256 points a period each step turns by 2 pi / 256, and the polygon departs from the circle
// by 1 - cos(pi / 256) = 7.5e-5 of the radius. Sampled at the solvers' 20 steps a period it
// was a 20-gon (1 - cos(pi / 20) = 1.2 %, visible).
TEST(TrajectoriesExperiment, TheExactPhaseCurveIsSmooth) {
  const CsvTable t = case_table("phase-harmonic", "exact");
  double widest = 0;
  for (size_t i = 1; i < t.rows.size(); ++i) {
    const double a = std::atan2(t.row(i - 1).number("v"), t.row(i - 1).number("x"));
    const double b = std::atan2(t.row(i).number("v"), t.row(i).number("x"));
    widest = std::max(widest, std::abs(std::remainder(b - a, 2 * std::numbers::pi)));
  }
  EXPECT_LE(widest, 2 * std::numbers::pi / 256 * (1 + 1e-9));
  EXPECT_GT(widest, 0);
}

// Every quick table of the experiment, assembled as the suite does.
Tables all_tables(const std::string& experiment) {
  Tables tables;
  for (const auto& c : find_experiment(experiment).cases(SuiteConfig{true})) {
    CsvTable& t = tables[c.table];
    t.name = c.table;
    t.header = c.header;
    for (auto& row : c.run()) t.rows.push_back(std::move(row));
  }
  return tables;
}

size_t rows_selected(const CsvTable& t, const Series& s) {
  size_t n = 0;
  for (const auto& r : t.records()) {
    bool all = true;
    for (const auto& w : s.where) all = all && r.text(w.column) == w.equals;
    n += all;
  }
  return n;
}

// Numbers a reader sees (titles, legends) have at most 4 significant digits.
void expect_short_numbers(const std::string& text) {
  static const std::regex number(R"([0-9]+(\.[0-9]+)?)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
    std::string digits;
    for (char c : it->str()) if (c != '.') digits += c;
    digits.erase(0, digits.find_first_not_of('0'));
    EXPECT_LE(digits.size(), 4u) << "'" << it->str() << "' in: " << text;
  }
}

// A panel's series are there to draw: computed points, or named columns and rows of the table;
// the numbers of its titles are short.
void expect_drawable(const CsvTable& t, const Panel& p) {
  expect_short_numbers(p.title);
  for (const auto& s : p.series) {
    expect_short_numbers(s.title);
    if (s.x.empty()) {
      EXPECT_FALSE(s.points.empty()) << s.title;
      continue;
    }
    EXPECT_NO_THROW(t.column_index(s.x));
    EXPECT_NO_THROW(t.column_index(s.y));
    EXPECT_GT(rows_selected(t, s), 0u) << p.title << " / " << s.title;
  }
}

// What every figure must be: in style (figure_style.h), a title whose numbers are short,
// and every panel's series drawable from the figure's own table.
void expect_drawable_figure(const Tables& tables, const Figure& f) {
  const CsvTable& t = tables.at(f.table);
  for (const auto& problem : style_problems(f)) ADD_FAILURE() << problem;
  EXPECT_FALSE(f.panels.empty());
  expect_short_numbers(f.title);
  for (const auto& p : f.panels) expect_drawable(t, p);
}

// What a figure describes is there to draw: every series that reads a table names its columns
// and selects rows of it; a grid of panels has one key, below, never over the data; the lab
// link says the scene, solvers, dt and T of the table it was drawn from.
TEST(TrajectoriesExperiment, FiguresDescribeTheirTablesRowsWithOneKeyAndTheirLabSettings) {
  const Tables tables = all_tables("trajectories");
  const auto figures = find_experiment("trajectories").figures(tables);
  ASSERT_GE(figures.size(), 6u);
  for (const auto& f : figures) {
    SCOPED_TRACE(f.name);
    expect_drawable_figure(tables, f);
    const CsvTable& t = tables.at(f.table);
    if (f.panels.size() > 1) {
      for (const auto& p : f.panels) EXPECT_EQ(p.key, KeyPlace::below) << p.title;
    }
    if (f.panels.size() > 1) {
      EXPECT_TRUE(f.shared_key);
    }
    if (f.name.rfind("phase-error-", 0) == 0) continue;  // one dt per order: no single lab setting
    ASSERT_TRUE(f.lab.has_value());
    EXPECT_EQ(f.name.substr(f.name.find('-') + 1).rfind(f.lab->scene, 0), 0u) << f.lab->scene;
    if (std::find(t.header.begin(), t.header.end(), "dt") != t.header.end()) {
      EXPECT_EQ(f.lab->dt, t.row(0).number("dt"));
    } else {  // the chains' table: the dt its title states
      EXPECT_NE(f.title.find("dt = " + format_significant(f.lab->dt, 3)), std::string::npos) << f.title;
    }
    std::vector<std::string> solvers = distinct(t, "solver");
    std::erase_if(solvers, [](const std::string& s) { return s == "exact" || s == "reference"; });
    EXPECT_EQ(f.lab->solvers, solvers);
    if (std::find(t.header.begin(), t.header.end(), "t") != t.header.end()) {  // the apex table has none
      double t_end = 0;
      for (const auto& r : t.records()) t_end = std::max(t_end, r.number("t"));
      EXPECT_NEAR(f.lab->t_end, t_end, 1e-9 * t_end);
    }
  }
}

// The bounces experiment's figures: as above, and their lab links' contact rule and dt.
TEST(BouncesExperiment, FiguresDescribeTheirTablesRowsAndLabSettings) {
  const Tables tables = all_tables("bounces");
  const auto figures = find_experiment("bounces").figures(tables);
  ASSERT_EQ(figures.size(), 5u);
  for (const auto& f : figures) {
    SCOPED_TRACE(f.name);
    expect_drawable_figure(tables, f);
    if (f.name.ends_with("-references")) continue;  // adaptive: no dt
    ASSERT_TRUE(f.lab.has_value());
    EXPECT_EQ(f.lab->scene, "bouncing-ball");
    const auto contact = std::find_if(f.lab->parameters.begin(), f.lab->parameters.end(),
                                      [](const auto& p) { return p.first == "contact"; });
    ASSERT_NE(contact, f.lab->parameters.end());
    EXPECT_EQ(contact->second, f.name.ends_with("-event") ? "event" : "course");
    EXPECT_NE(f.title.find("dt = " + format_significant(f.lab->dt, 3)), std::string::npos) << f.title;
  }
}

}  // namespace
}  // namespace solverlab
