// `solverlab check SOLVER --out DIR` (reports/check_card.h): the solver's card, with its
// stability region drawn from the code and its declared boundary |R(z)| = 1 over it.
//   euler: the card, its region as a complete PNG and an SVG, the declared boundary in the
//     figure's description and data (every point on Euler's circle |1 + z| = 1), and a sentence
//     saying the drawn region and the boundary agree at all (8/0.1 + 1)(12/0.1 + 1) points;
//   a wrong declared R(z) (rk4's code declaring 1 + z + z^2/2 + z^3/6), registered in a forked
//     child: the card says they disagree, at as many points as an independent count of where
//     |R4(z)| <= 1 and |R3(z)| <= 1 differ on that grid;
//   the output rules: an existing card needs --force, a file as --out is exit 2 before any work,
//     a solver without a one-step R(z) (velocity-verlet) gets a card saying why it has no region.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "experiments/experiment.h"
#include "experiments/metrics/check_card_tables.h"
#include "experiments/metrics/stability_functions.h"
#include "experiments/metrics/solver_check.h"
#include "reports/check_card.h"
#include "solvers/registry.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_cli;

// The PNG signature at the start and the IEND chunk (length 0, "IEND", its CRC) at the end:
// a file gnuplot finished writing.
bool is_complete_png(const std::string& path) {
  const std::string bytes = read_file(path);
  const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() > 20 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The --quick grid of the stability-regions experiment: Re z in [-6, 2], Im z in [-6, 6], step 0.1.
constexpr int grid_nx = 8 * 10 + 1, grid_ny = 12 * 10 + 1;

TEST(CheckCard, EulerCardDrawsItsRegionWithTheDeclaredBoundary) {
  const auto r = run_cli("check euler --quick --out euler_card");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = read_file("euler_card/euler.html"), md = read_file("euler_card/euler.md");
  ASSERT_FALSE(html.empty());
  ASSERT_FALSE(md.empty());
  // The card the report has: its formula from solvers/euler.cpp's header.
  EXPECT_TRUE(contains(html, "s2 = s1 + h f(t, s1)")) << html;
  EXPECT_TRUE(contains(html, "src=\"stability-regions/euler-region.png\"")) << html;
  EXPECT_TRUE(contains(md, "(stability-regions/euler-region.png)")) << md;
  EXPECT_TRUE(is_complete_png("euler_card/stability-regions/euler-region.png"));
  EXPECT_TRUE(contains(read_file("euler_card/stability-regions/euler-region.svg"), "</svg>"));
  // The declared boundary is a series of the figure the card draws (the experiment's, from its
  // tables), over the map of the solver's grid, and its data lie on |1 + z| = 1.
  const Tables tables = {
      {"stability-regions-euler", CsvTable{"stability-regions-euler", stability_map_header(), {}}},
      {"stability-regions-boundary", CsvTable{"stability-regions-boundary", {"solver", "re", "im"}, {{"euler", "0", "0"}}}}};
  const auto figures = find_experiment("stability-regions").figures(tables);
  ASSERT_EQ(figures.size(), 1u);
  ASSERT_EQ(figures[0].panels.size(), 1u);
  const Panel& panel = figures[0].panels[0];
  ASSERT_TRUE(panel.colour_map);
  EXPECT_EQ(panel.colour_map->table, "stability-regions-euler");
  ASSERT_EQ(panel.series.size(), 1u);
  EXPECT_EQ(panel.series[0].table, "stability-regions-boundary");
  ASSERT_EQ(panel.series[0].where.size(), 1u);
  EXPECT_EQ(panel.series[0].where[0].column, "solver");
  EXPECT_EQ(panel.series[0].where[0].equals, "euler");
  EXPECT_EQ(panel.series[0].x, "re");
  EXPECT_EQ(panel.series[0].y, "im");
  EXPECT_TRUE(contains(read_file("euler_card/stability-regions/euler-region.gp"), "stability-regions-boundary.csv"));
  std::ifstream boundary("euler_card/stability-regions/stability-regions-boundary.csv");
  std::string line;
  std::getline(boundary, line);
  EXPECT_EQ(line, "solver,re,im");
  int points = 0;
  while (std::getline(boundary, line)) {
    double re = 0, im = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "euler,%lf,%lf", &re, &im), 2) << line;
    EXPECT_NEAR(std::abs(std::complex<double>(1 + re, im)), 1, 1e-9) << line;
    ++points;
  }
  EXPECT_GE(points, 100);
  // The flip of the wrong solver's sentence below.
  EXPECT_TRUE(contains(html, "agree at every one of the " + std::to_string(grid_nx * grid_ny) + " grid points")) << html;
  EXPECT_FALSE(contains(html, "DISAGREES"));
}

// rk4's code declaring rk3's R(z), registered in a forked child (a death test's fork) so that it
// never reaches the registry the other tests of this process iterate over.
TEST(CheckCard, AWrongDeclaredStabilityFunctionGetsACardThatSaysItsRegionDisagrees) {
  const auto child = [] {
    SolverEntry wrong = find_solver("rk4");
    wrong.name = "card-wrong-r";
    wrong.family = "test";
    wrong.properties.stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(3)}; };
    register_solver(wrong);
    fs::create_directories("wrong-card");
    const SolverCheck check = check_solver("card-wrong-r", true);
    const CheckCardResult card = write_check_card("wrong-card", check, check_card_tables(check));
    // Where rk4's region and rk3's differ on the grid, counted from the two polynomials.
    long differ = 0;
    for (int j = 0; j < grid_ny; ++j)
      for (int i = 0; i < grid_nx; ++i) {
        const std::complex<double> z(-6 + 8.0 * i / (grid_nx - 1), -6 + 12.0 * j / (grid_ny - 1));
        const auto r3 = 1.0 + z + z * z / 2.0 + z * z * z / 6.0;
        const auto r4 = r3 + z * z * z * z / 24.0;
        differ += (std::abs(r4) <= 1 + 1e-12) != (std::abs(r3) <= 1 + 1e-12);
      }
    const std::string html = read_file(card.html);
    const std::string sentence = "DISAGREES with the declared boundary |R(z)| = 1 at " + std::to_string(differ) + " of the " +
                                 std::to_string(grid_nx * grid_ny) + " grid points";
    const bool ok = differ > 0 && contains(html, sentence) && contains(read_file(card.markdown), sentence) &&
                    is_complete_png(card.region_png);
    if (!ok) std::fprintf(stderr, "expected \"%s\" and a PNG at '%s' in:\n%s", sentence.c_str(), card.region_png.c_str(),
                          html.c_str());
    std::fflush(nullptr);
    std::_Exit(ok ? 0 : 1);  // no exit handlers in the child (cli_helpers.h's removes the parent's folder)
  };
  EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

TEST(CheckCard, AnExistingCardNeedsForceAndABadOutIsExitTwo) {
  ASSERT_EQ(run_cli("check euler --quick --out again").exit_code, 0);
  const auto refused = run_cli("check euler --quick --out again");
  testing::expect_usage_error(refused, "pass --force");
  EXPECT_EQ(run_cli("check euler --quick --out again --force").exit_code, 0);
  std::ofstream("a-file") << "not a folder\n";
  testing::expect_usage_error(run_cli("check euler --out a-file"), "a-file");
  EXPECT_EQ(read_file("a-file"), "not a folder\n");
}

TEST(CheckCard, ASolverWithoutAOneStepStabilityFunctionGetsACardWithoutARegion) {
  const auto r = run_cli("check velocity-verlet --quick --out verlet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(read_file("verlet/velocity-verlet.html"), "No region drawn"));
  EXPECT_FALSE(fs::exists("verlet/stability-regions"));
}

}  // namespace
}  // namespace solverlab
