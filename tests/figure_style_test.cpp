// Figures that read at a glance, checked on their descriptions (reports/figure_style.h,
// reports/palette.h), no drawing needed:
//   the palette: at least 12 colours, every two (and each against the reference's grey and the
//     highlight's black) at least 20 apart in CIELAB (CIE76 Delta E, computed here from sRGB);
//   every two registered solvers differ in colour or point shape (so their curves differ in
//     colour or marker in any figure), a solver registered at run time too;
//   the style check flips: two titled curves of one look, 9 curves without a reason, are
//     reported; distinct looks, a reason, are not;
//   every described figure the experiments draw from a suite's tables (the quick suite's, and
//     the full suite's under the Suite label) passes it, and its script puts every key outside
//     the plot; figures still on a gnuplot script are skipped, named.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "reports/figure_gnuplot.h"
#include "reports/figure_style.h"
#include "reports/palette.h"
#include "solvers/registry.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

// sRGB "#rrggbb" to CIELAB (D65 white; IEC 61966-2-1 linearisation, CIE 15:2004 formulas).
std::array<double, 3> lab(const std::string& hex) {
  double rgb[3];
  for (int i = 0; i < 3; ++i) {
    const double c = std::stoi(hex.substr(1 + 2 * size_t(i), 2), nullptr, 16) / 255.0;
    rgb[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  const double x = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
  const double y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const double z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
  auto f = [](double t) { return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

double delta_e(const std::string& a, const std::string& b) {
  const auto p = lab(a), q = lab(b);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

TEST(Palette, TwelveColoursOrMoreTellApart) {
  std::vector<std::string> colours = palette_colours();
  ASSERT_GE(colours.size(), 12u);
  colours.push_back(style_of(reference_look()).colour);
  colours.push_back(style_of(highlight_look()).colour);
  for (size_t i = 0; i < colours.size(); ++i)
    for (size_t j = 0; j < i; ++j) EXPECT_GE(delta_e(colours[i], colours[j]), 20) << colours[i] << " " << colours[j];
}

// A failed run is drawn as a cross (failure_point) in its solver's colour: no solver's own
// points may be that cross, or a failure reads as a run (gsl-rk8pd's points were crosses).
TEST(Palette, NoSolversPointsAreTheFailureCross) {
  for (const auto& e : solver_registry())
    EXPECT_NE(style_of(solver_look(e.name)).point, failure_point) << e.name;
}

TEST(Palette, EveryTwoRegisteredSolversDifferInColourOrMarker) {
  static const SolverEntry& added = [] {  // a solver registered at run time gets a look of its own
    SolverEntry e;
    e.name = "registered-palette-test";
    e.summary = "a solver registered by figure_style_test";
    e.properties.order = 1;
    e.properties.f_evals_per_step = 1;
    e.make = [](const Parameters& p) { return find_solver("euler").make(p); };
    return std::ref(register_solver(std::move(e)));
  }();
  std::map<std::pair<std::string, int>, std::string> seen;
  for (const auto& e : solver_registry()) {
    const Style s = style_of(solver_look(e.name));
    const auto [it, fresh] = seen.emplace(std::pair{s.colour, s.point}, e.name);
    EXPECT_TRUE(fresh) << e.name << " and " << it->second << " share colour " << s.colour << " and point " << s.point;
  }
  EXPECT_TRUE(seen.size() == solver_registry().size() && !added.name.empty());
  // The pairs the old seven-colour palette gave one colour and marker or one colour.
  for (const auto& [a, b] : {std::pair{"odeint-rosenbrock4", "gsl-msbdf"}, {"velocity-verlet", "gsl-rk2imp"},
                             {"odeint-mclachlan4", "gsl-rk4imp"}})
    EXPECT_NE(style_of(solver_look(a)).colour, style_of(solver_look(b)).colour) << a << " " << b;
}

Figure one_panel(std::vector<Series> series) {
  Figure f;
  f.name = f.table = "t";
  Panel p;
  p.series = std::move(series);
  f.panels = {p};
  return f;
}

TEST(FigureStyle, TwoCurvesOfOneLookAreReported) {
  const Series a{.title = "a", .mark = Mark::line_and_points, .look = slot_look(0), .x = "x", .y = "y"};
  Series b = a;
  b.title = "b";
  EXPECT_EQ(style_problems(one_panel({a, b})).size(), 1u);
  b.look = slot_look(1);
  EXPECT_TRUE(style_problems(one_panel({a, b})).empty());
  // The same look under one title (a curve in pieces, a run's marks) is one curve.
  b.look = a.look, b.title = "a";
  EXPECT_TRUE(style_problems(one_panel({a, b})).empty());
  // One colour, lines only, told apart by the dash.
  Series c = a, d = a;
  c.mark = d.mark = Mark::line;
  d.title = "d", d.look.dash = 2;
  EXPECT_TRUE(style_problems(one_panel({c, d})).empty());
  d.look.dash = 0;
  EXPECT_EQ(style_problems(one_panel({c, d})).size(), 1u);
}

TEST(FigureStyle, MoreThanEightCurvesNeedAReason) {
  std::vector<Series> nine;
  for (int k = 0; k < 9; ++k)
    nine.push_back({.title = "s" + std::to_string(k), .mark = Mark::line, .look = slot_look(k), .x = "x", .y = "y"});
  Figure f = one_panel({nine.begin(), nine.end() - 1});
  EXPECT_TRUE(style_problems(f).empty());
  f = one_panel(nine);
  EXPECT_EQ(style_problems(f).size(), 1u);
  f.panels[0].crowded_because = "a test";
  EXPECT_TRUE(style_problems(f).empty());
}

// Every "set key" of a script puts the key outside the plot, or is the shared key's own strip
// (an empty plot drawn after the panels' "# the shared key" comment).
std::string key_inside(const std::string& script) {
  bool strip = false;
  std::istringstream in(script);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# panel", 0) == 0) strip = false;
    if (line == "# the shared key") strip = true;
    if (line.rfind("set key", 0) == 0 && line.find(" outside ") == std::string::npos && !strip) return line;
  }
  return "";
}

// The experiments' figures from the tables of the suite folder `dir`.
void check_every_figure(const std::string& dir) {
  int described = 0;
  for (const auto& e : experiment_registry()) {
    const fs::path folder = fs::path(dir) / e.name;
    if (!fs::is_directory(folder)) continue;
    Tables tables;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().extension() == ".csv") {
        CsvTable t = read_csv(entry.path().string());
        t.name = entry.path().stem().string();
        tables[t.name] = t;
      }
    for (const Figure& f : e.figures(tables)) {
      if (!is_described(f)) {
        ADD_FAILURE() << f.name << ": no panels or frames";
        continue;
      }
      ++described;
      for (const auto& problem : style_problems(f)) ADD_FAILURE() << problem;
      const std::string inside = key_inside(gnuplot_body(f));
      EXPECT_EQ(inside, "") << f.name << ": a key inside the plot";
    }
  }
  EXPECT_GT(described, 20);
}

TEST(SuiteFigureStyle, EveryDescribedFigureOfTheQuickSuiteReadsAtAGlance) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  check_every_figure(s.dir);
}

TEST(SuiteFigureStyle, EveryDescribedFigureOfTheFullSuiteReadsAtAGlance) {
  const auto s = testing::cached_suite("full", "");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  check_every_figure(s.dir);
}

}  // namespace
}  // namespace solverlab
