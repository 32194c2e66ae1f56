// Animations: the suite's GIFs and `solverlab animate`, read back by
// parsing the GIF itself (header, blocks, one image descriptor a frame; not the renderer's word),
// and the energy errors the panels print, against theory:
//   velocity Verlet on x'' = -w^2 x from (x0, 0) with h w < 2: the step map conserves
//     Q = v^2 + w^2 (1 - (h w)^2/4) x^2 exactly, and its positions are x_n = x0 cos(n theta),
//     cos theta = 1 - (h w)^2/2 (the recurrence x_{n+1} = 2 cos theta x_n - x_{n-1} with
//     x_1 = x0 (1 - (h w)^2/2)), so E/E0 - 1 = -((h w)^2/4) sin^2(n theta): bounded by
//     (h w)^2/4, never above 0;
//   forward Euler on Kepler gains energy at every pericentre passage: its error grows.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

#include "experiments/animation.h"
#include "experiments/experiment.h"
#include "reports/figure_style.h"
#include "tests/cli_helpers.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

// The GIF as its blocks say: a GIF89a header, a logical screen, then extensions and images
// until the trailer (0x3B). frames: image descriptors (0x2C).
struct Gif {
  bool valid = false;
  int frames = 0;
  std::string error;
};

Gif parse_gif(const std::string& d) {
  Gif g;
  const size_t n = d.size();
  auto byte = [&](size_t i) { return static_cast<unsigned char>(d[i]); };
  if (n < 13 || d.compare(0, 6, "GIF89a") != 0) return g.error = "no GIF89a header", g;
  size_t p = 13;
  if (byte(10) & 0x80) p += 3u << ((byte(10) & 7) + 1);  // global colour table
  auto sub_blocks = [&] {
    while (p < n) {
      const size_t len = byte(p++);
      if (len == 0) return true;
      p += len;
    }
    return false;
  };
  while (p < n) {
    const unsigned char b = byte(p++);
    if (b == 0x3B) return g.valid = true, g;
    if (b == 0x21) {  // extension: label, sub-blocks
      if (++p > n || !sub_blocks()) return g.error = "truncated extension", g;
    } else if (b == 0x2C) {  // image: descriptor, local table, LZW code size, data
      if (p + 10 > n) return g.error = "truncated image descriptor", g;
      const unsigned char flags = byte(p + 8);
      p += 9;
      if (flags & 0x80) p += 3u << ((flags & 7) + 1);
      ++p;
      if (!sub_blocks()) return g.error = "truncated image data", g;
      ++g.frames;
    } else {
      return g.error = "unknown block " + std::to_string(b), g;
    }
  }
  g.error = "no trailer";
  return g;
}

TEST(Animations, TheGifParserCountsFramesAndRefusesABrokenFile) {
  // A 1x1 two-frame GIF89a, byte by byte: header, screen (no table), GCE + image twice, trailer.
  const std::string frame = std::string("\x21\xF9\x04\x00\x0A\x00\x00\x00", 8) +
                            std::string("\x2C\x00\x00\x00\x00\x01\x00\x01\x00\x80\x00\x00\x00\x00\x00\x00", 16) +
                            std::string("\x02\x02\x44\x01\x00", 5);
  const std::string gif = std::string("GIF89a\x01\x00\x01\x00\x00\x00\x00", 13) + frame + frame + "\x3B";
  EXPECT_TRUE(parse_gif(gif).valid) << parse_gif(gif).error;
  EXPECT_EQ(parse_gif(gif).frames, 2);
  EXPECT_FALSE(parse_gif(gif.substr(0, gif.size() - 3)).valid);
  EXPECT_FALSE(parse_gif("GIF87a" + gif.substr(6)).valid);
}

// The suite's three animations, as a user makes them: relative --out, from a scratch folder.
TEST(Animations, TheSuiteDrawsThreeGifsOfFortyFramesUnderThreeMegabytesEmbedded) {
  const auto r = testing::run_cli("suite --quick --only animations --out anim --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = testing::report_html("anim"), md = testing::read_file("anim/report.md");
  for (const std::string name : {"animation-kepler", "animation-rope-chain", "animation-bouncing-ball"}) {
    const std::string path = "anim/animations/" + name + ".gif";
    ASSERT_TRUE(fs::is_regular_file(path)) << path;
    const Gif g = parse_gif(testing::read_file(path));
    EXPECT_TRUE(g.valid) << path << ": " << g.error;
    EXPECT_GE(g.frames, 40) << path;
    EXPECT_LT(fs::file_size(path), 3u * 1024 * 1024) << path;
    EXPECT_NE(html.find("<img src=\"animations/" + name + ".gif\""), std::string::npos) << name;
    EXPECT_NE(md.find("](animations/" + name + ".gif)"), std::string::npos) << name;
    EXPECT_FALSE(fs::exists("anim/animations/" + name + ".png")) << "an animation is drawn as a GIF only";
  }
}

TEST(Animations, AnimateWritesTheRequestedFramesToARelativePath) {
  fs::create_directories("gifs");
  const auto r = testing::run_cli("animate harmonic --solver euler --solver velocity-verlet --dt 0.1 --t-end 4 "
                                  "--frames 12 --out gifs/h.gif");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Gif g = parse_gif(testing::read_file("gifs/h.gif"));
  EXPECT_TRUE(g.valid) << g.error;
  EXPECT_EQ(g.frames, 12);
  // --force replaces our own earlier file.
  const auto again = testing::run_cli("animate harmonic --solver rk4 --dt 0.1 --t-end 4 --frames 5 --out gifs/h.gif "
                                      "--force");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(parse_gif(testing::read_file("gifs/h.gif")).frames, 5);
  EXPECT_EQ(std::distance(fs::directory_iterator("gifs"), fs::directory_iterator{}), 1) << "a temporary left behind";
}

TEST(Animations, AnimateRefusesBadInputBeforeAnyWork) {
  fs::create_directories("bad");
  { std::ofstream("bad/mine.gif") << "not ours to replace"; }
  const std::string ok = " --dt 0.1 --t-end 1 --out bad/a.gif";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"animate nope --solver euler" + ok, "unknown problem 'nope'; valid: harmonic"},
      {"animate kepler --solver nope" + ok, "unknown solver 'nope'; valid: euler"},
      {"animate kepler" + ok, "--solver is required"},
      {"animate kepler --solver euler --dt 0 --t-end 1 --out bad/a.gif", "--dt must be a finite number > 0"},
      {"animate kepler --solver euler --dt -0.1 --t-end 1 --out bad/a.gif", "--dt must be a finite number > 0"},
      {"animate kepler --solver euler --frames 1" + ok, "--frames='1' must be an integer >= 2"},
      {"animate kepler --solver euler --frames 5000" + ok, "--frames must be an integer from 2 to 1000, got 5000"},
      {"animate kepler --solver euler --dt 0.1 --t-end 1.05 --out bad/a.gif", "not a whole number of steps"},
      {"animate kepler --solver euler --dt 0.1 --t-end 1 --out bad/mine.gif", "pass --force"},
      {"animate kepler --solver euler --dt 0.1 --t-end 1 --out /dev/null", "device, FIFO or socket"},
      {"animate kepler --solver euler --dt 0.1 --t-end 1 --out /dev/null --force", "device, FIFO or socket"},
      {"animate kepler --solver euler --dt 0.1 --t-end 1 --out bad --force", "is a directory"},
      {"animate kepler --solver euler --dt 0.1 --t-end 1 --out - --force", "not standard output"},
  };
  for (const auto& [arguments, part] : cases) {
    SCOPED_TRACE(arguments);
    testing::expect_usage_error(testing::run_cli(arguments), part);
  }
  EXPECT_EQ(testing::read_file("bad/mine.gif"), "not ours to replace");
  EXPECT_EQ(std::distance(fs::directory_iterator("bad"), fs::directory_iterator{}), 1) << "something was written";
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is no longer a character device";
}

// Each frame's panel titles as the description gives them: label, time and energy error.
struct Printed {
  int frame;
  std::string label;
  double t, energy_error;
};
std::vector<Printed> printed(const Figure& f) {
  std::vector<Printed> out;
  const std::regex title(R"re(^([^\n]*)\nt = ([0-9.]+)   ΔE/\|E0\| = ([-+0-9.e]+)$)re");
  for (size_t frame = 0; frame < f.frames.size(); ++frame)
    for (const auto& p : f.frames[frame]) {
      std::smatch m;
      if (std::regex_match(p.title, m, title)) out.push_back({int(frame), m[1], std::stod(m[2]), std::stod(m[3])});
    }
  return out;
}

TEST(Animations, VelocityVerletsPrintedEnergyErrorIsTheoryOnTheOscillator) {
  Animation a;
  a.name = "theory";
  a.problem = "harmonic";
  a.panels = {{"velocity-verlet", "velocity-verlet"}};
  const double h = 0.1;
  a.dt = h;
  a.t_end = 10;
  a.frames = 26;  // 4 samples a frame, 101 samples: one a step, frame f at step 4 f
  const auto text = printed(animation_figure(a, animation_table(a)));
  ASSERT_EQ(text.size(), 26u);
  const double theta = std::acos(1 - h * h / 2), bound = h * h / 4;
  double lowest = 0;
  for (const auto& p : text) {
    const long n = std::lround(p.t / h);
    EXPECT_EQ(n, 4L * p.frame);
    const double theory = -bound * std::pow(std::sin(double(n) * theta), 2);
    EXPECT_NEAR(p.energy_error, theory, 0.006 * std::abs(theory) + 1e-12) << "t = " << p.t;  // printed to 3 digits
    EXPECT_LE(p.energy_error, 0.0);
    EXPECT_GE(p.energy_error, -bound * (1 + 1e-9));
    lowest = std::min(lowest, p.energy_error);
  }
  EXPECT_LT(lowest, -0.9 * bound) << "the bound (h w)^2/4 is reached near x = 0";
}

TEST(Animations, TheSuitesKeplerPanelsPrintEulersGrowingErrorAndVerletsBoundedOne) {
  const Experiment& e = find_experiment("animations");
  CsvTable t;
  t.name = "animation-kepler";
  for (const auto& c : e.cases(SuiteConfig{true}))
    if (c.table == t.name) {
      t.header = c.header;
      for (auto& row : c.run()) t.rows.push_back(std::move(row));
    }
  const auto figures = e.figures(Tables{{t.name, t}});
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_GE(figures[0].frames.size(), 40u);
  std::map<std::string, std::vector<double>> errors;
  for (const auto& p : printed(figures[0])) errors[p.label].push_back(p.energy_error);
  const auto& euler = errors["euler"];
  const auto& verlet = errors["velocity-verlet"];
  ASSERT_GE(euler.size(), 40u);
  ASSERT_EQ(verlet.size(), euler.size());
  // Euler: every printed value >= the one before (to the printed digits), and large at the end.
  for (size_t i = 1; i < euler.size(); ++i) EXPECT_GE(euler[i], euler[i - 1] * (1 - 0.006)) << "frame " << i;
  EXPECT_GT(euler.back(), euler[1]);
  EXPECT_GT(euler.back(), 0.1);
  // Verlet: bounded, no drift: the last third's largest |error| within twice the first third's.
  double first = 0, last = 0;
  const size_t third = verlet.size() / 3;
  for (size_t i = 0; i < third; ++i) first = std::max(first, std::abs(verlet[i]));
  for (size_t i = verlet.size() - third; i < verlet.size(); ++i) last = std::max(last, std::abs(verlet[i]));
  EXPECT_LT(last, 2 * first);
  EXPECT_LT(last, 0.02);
  EXPECT_GT(euler.back(), 10 * std::max(first, last));
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// `solverlab animate` names the step in the title when it has no other: to 4 significant
// digits (dt = pi/100 was printed as 0.031415926535897934). The frames all show one window,
// each panel's current point is the table's row of that sample, and the lab link replays the
// same scene, solvers, dt and T.
TEST(Animations, TheDescriptionShowsEachSampleInOneWindowWithAShortTitleAndTheLabSettings) {
  Animation a;
  a.name = "kepler";
  a.problem = "kepler";
  a.panels = {{"euler", "euler"}, {"velocity-verlet", "velocity-verlet"}};
  a.dt = std::numbers::pi / 100;
  a.t_end = 200 * a.dt;
  a.frames = 11;
  const CsvTable t = animation_table(a);
  const Figure f = animation_figure(a, t);
  EXPECT_NE(f.title.find("dt = 0.03142"), std::string::npos) << f.title;
  EXPECT_EQ(f.title.find("0.0314159"), std::string::npos) << f.title;
  ASSERT_EQ(f.frames.size(), 11u);
  for (const auto& problem : style_problems(f)) ADD_FAILURE() << problem;
  for (size_t frame = 0; frame < f.frames.size(); ++frame) {
    ASSERT_EQ(f.frames[frame].size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      const Panel& p = f.frames[frame][i];
      EXPECT_EQ(p.x.min, f.frames[0][0].x.min);
      EXPECT_EQ(p.y.max, f.frames[0][0].y.max);
      const Series& now = p.series.back();
      // Frame f at sample f * samples_per_frame (4 for a single point): its rows, one point.
      const std::vector<RowFilter> expected = {{"panel", std::to_string(i + 1)}, {"sample", std::to_string(4 * frame)}};
      ASSERT_EQ(now.where.size(), 2u);
      for (size_t k = 0; k < 2; ++k) EXPECT_EQ(now.where[k].equals, expected[k].equals) << now.where[k].column;
    }
  }
  ASSERT_TRUE(f.lab.has_value());
  EXPECT_EQ(f.lab->scene, "kepler");
  EXPECT_EQ(f.lab->solvers, (std::vector<std::string>{"euler", "velocity-verlet"}));
  EXPECT_EQ(f.lab->dt, a.dt);
  EXPECT_EQ(f.lab->t_end, a.t_end);
}

}  // namespace
}  // namespace solverlab
