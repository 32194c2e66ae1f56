// reports/figure_gnuplot.h: a figure description as gnuplot commands.
//   the script reads columns by name and masks the rows a filter leaves out; the text of the
//     description is plain (noenhanced) while log tics use 10^{n}; computed points become a
//     datablock; a filter value gnuplot cannot match (a comma) is refused;
//   drawn by gnuplot: the filtered series' data range is exactly the filtered rows' (rk4's
//     errors 1e-6..1e-3, not euler's up to 0.5), and a grid with a shared key draws a complete PNG.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "reports/figure_gnuplot.h"
#include "reports/gnuplot.h"
#include "reports/palette.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

// A convergence-like table: rk4 (errors 1e-3 .. 1e-6) then euler (0.5 .. 0.05).
const char* const kTable =
    "solver,dt,error\n"
    "rk4,0.1,1e-3\nrk4,0.05,6.25e-5\nrk4,0.025,1e-6\n"
    "euler,0.1,0.5\neuler,0.05,0.25\neuler,0.025,0.05\n";

Figure convergence_figure(const std::vector<std::string>& solvers) {
  Figure f;
  f.name = "conv";
  f.table = "conv";
  f.title = "Convergence: E_0 and e^{2k} as written";
  Panel p;
  p.x = {.label = "step size dt (s)", .scale = Scale::log};
  p.y = {.label = "error", .scale = Scale::log};
  for (const auto& s : solvers)
    p.series.push_back({.title = s, .mark = Mark::line_and_points, .look = solver_look(s),
                        .where = {{"solver", s}}, .x = "dt", .y = "error"});
  f.panels = {p};
  return f;
}

TEST(FigureGnuplot, ReadsColumnsByNameAndMasksFilteredRows) {
  const std::string body = gnuplot_body(convergence_figure({"rk4"}));
  EXPECT_NE(body.find("set datafile columnheaders"), std::string::npos);
  EXPECT_NE(body.find("'conv.csv' using (column(\"dt\")):((strcol(\"solver\") eq 'rk4') ? column(\"error\") : NaN)"),
            std::string::npos)
      << body;
  EXPECT_NE(body.find("set format x '10^{%L}'"), std::string::npos);
  EXPECT_NE(body.find("title 'Convergence: E_0 and e^{2k} as written' font ',14' noenhanced"), std::string::npos);
  EXPECT_NE(body.find("title 'rk4' noenhanced"), std::string::npos);
  EXPECT_NE(body.find("set xlabel 'step size dt (s)' noenhanced"), std::string::npos);
}

TEST(FigureGnuplot, ComputedPointsAreADatablock) {
  Figure f;
  f.name = f.table = "pts";
  Panel p;
  p.series.push_back({.title = "exact", .look = reference_look(), .points = {{0, 1}, {0.5, 2.25}, {1, 4}}});
  f.panels = {p};
  const std::string body = gnuplot_body(f);
  EXPECT_NE(body.find("$points_0_0_0 << EOD\nx,y\n0,1\n0.5,2.25\n1,4\nEOD\n"), std::string::npos) << body;
  EXPECT_NE(body.find("$points_0_0_0 using 1:2 with lines"), std::string::npos) << body;
}

TEST(FigureGnuplot, RefusesAFilterValueGnuplotCannotMatch) {
  Figure f = convergence_figure({"rk4"});
  f.panels[0].series[0].where = {{"solver", "a, b"}};
  EXPECT_THROW(gnuplot_body(f), std::logic_error);
}

TEST(FigureGnuplot, LongTitlesAreWrappedNotClipped) {
  Figure f = convergence_figure({"rk4"});
  f.width = 400;  // about 44 characters of 14-point text
  f.title = "Work-precision on rope-chain masses=16 stiffness=1e4: the course's solvers against the references";
  const std::string body = gnuplot_body(f);
  const auto start = body.find("set multiplot title \"") + 21;
  const std::string title = body.substr(start, body.find('"', start) - start);
  EXPECT_NE(title.find("\\n"), std::string::npos) << title;
  EXPECT_EQ(title.substr(0, 5), "Work-");  // the first letter is there
  for (size_t from = 0, to; from < title.size(); from = to + 2) {
    to = title.find("\\n", from);
    if (to == std::string::npos) to = title.size();
    EXPECT_LE(to - from, 400u / 9) << title.substr(from, to - from);
  }
}

struct Drawn {
  fs::path dir;
  Drawn() : dir(fs::temp_directory_path() / ("figure_gnuplot_test_" + std::to_string(::getpid()))) {
    fs::create_directories(dir);
    std::ofstream(dir / "conv.csv") << kTable;
  }
  ~Drawn() { fs::remove_all(dir); }
  // gnuplot's messages (its print goes to standard error) after running `script` in dir.
  std::string run(const std::string& script) const {
    std::ofstream(dir / "probe.gp") << script;
    const std::string command = "cd '" + dir.string() + "' && gnuplot -e \"fmt='png'; out='/dev/null'\" probe.gp 2>&1";
    std::string output;
    if (std::FILE* p = ::popen(command.c_str(), "r")) {
      char buffer[512];
      while (size_t n = std::fread(buffer, 1, sizeof buffer, p)) output.append(buffer, n);
      ::pclose(p);
    }
    return output;
  }
};

TEST(FigureGnuplot, GnuplotDrawsOnlyTheFilteredRows) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not on PATH";
  const Drawn d;
  const std::string out = d.run(gnuplot_script(convergence_figure({"rk4"})) +
                                "print sprintf('range %g %g', GPVAL_DATA_Y_MIN, GPVAL_DATA_Y_MAX)\n");
  EXPECT_NE(out.find("range 1e-06 0.001"), std::string::npos) << out;
  const std::string both = d.run(gnuplot_script(convergence_figure({"rk4", "euler"})) +
                                 "print sprintf('range %g %g', GPVAL_DATA_Y_MIN, GPVAL_DATA_Y_MAX)\n");
  EXPECT_NE(both.find("range 1e-06 0.5"), std::string::npos) << both;
}

TEST(FigureGnuplot, AGridWithASharedKeyDrawsACompletePng) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not on PATH";
  const Drawn d;
  Figure f = convergence_figure({"rk4", "euler"});
  f.panels.push_back(f.panels[0]);
  f.panels[0].title = "left: E_0";
  f.panels[1].title = "right, equal aspect";
  f.panels[1].equal_aspect = true;
  f.panels[1].lines = {{.at = 1e-4, .title = "floor"}};
  f.panels[1].labels = {{.x = 0.05, .y = 0.9, .text = "a_1 as written", .in_panel = true}};
  f.columns = 2;
  f.shared_key = true;
  f.width = 900;
  f.height = 400;
  const DrawResult r = draw_figure(d.dir.string(), f);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(fs::file_size(d.dir / "conv.png"), 1000u);
  if (const char* keep = std::getenv("SOLVERLAB_KEEP_FIGURE")) fs::copy_file(d.dir / "conv.png", keep, fs::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace solverlab
