// The lab (`solverlab lab`, lab/page/) in headless Chromium from file://: the page runs the
// wasm build of the same solvers and scenes and writes each run's final state into its DOM
// (#final-states); these must equal `solverlab run` of the same settings to 1e-12 relative
// (of the state's largest component). Every registered scene is opened, with its default
// parameters, and must show a control for each of them (controls come from the C++
// registries, never from the page's script). Skipped without Chromium or without the wasm
// build (scripts/test.sh builds it first).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "cli_helpers.h"
#include "problems/registry.h"
#include "reports/lab_link.h"
#include "solvers/registry.h"
#include "support/csv.h"
#include "support/format.h"
#include "support/names.h"

namespace fs = std::filesystem;

namespace solverlab {
namespace {

const char* chromium = "/usr/bin/chromium";

// `solverlab lab` once per build of the binary and page (the claims take seconds), shared by
// every test process: the stamp is the binary's and the page's modification times.
std::string lab_page() {
  const std::string dir = std::string(SOLVERLAB_TEST_CACHE) + "/lab";
  struct stat binary {}, page {};
  if (::stat(SOLVERLAB_BINARY, &binary) != 0 || ::stat(SOLVERLAB_LAB_PAGE, &page) != 0) return "";
  const std::string stamp = std::to_string(binary.st_mtime) + "/" + std::to_string(page.st_mtime);
  if (testing::read_file(dir + "/stamp") == stamp && fs::exists(dir + "/lab.html")) return dir + "/lab.html";
  const auto r = testing::run_cli("lab --out " + dir + " --force");
  if (r.exit_code != 0) return "";
  std::ofstream(dir + "/stamp") << stamp;
  return dir + "/lab.html";
}

#define SKIP_WITHOUT_LAB(page)                                                                     \
  if (::access(chromium, X_OK) != 0) GTEST_SKIP() << chromium << " is not installed";             \
  if (!fs::exists(SOLVERLAB_LAB_PAGE)) GTEST_SKIP() << "no wasm build (" << SOLVERLAB_LAB_PAGE     \
                                                    << "): cmake --preset wasm && cmake --build --preset wasm"; \
  const std::string page = lab_page();                                                             \
  ASSERT_FALSE(page.empty()) << "solverlab lab failed"

// The DOM after the page has run: virtual time lets the runs finish (the page marks
// #final-states data-done). The module compiles synchronously (cmake/wasm.cmake): an
// asynchronous compile runs in real time, which virtual time does not wait for, and the
// budget could end with no module (seen under ctest -j2, one page in ten). A longer budget
// is tried if the first ends before the runs do.
std::string page_dom(const std::string& page, const std::string& query) {
  // A profile of this process's own: ctest runs the browser tests in parallel, in one folder,
  // and two Chromiums sharing (and clearing) one profile lose each other's pages.
  const std::string profile = fs::absolute("out/chromium_lab_" + std::to_string(::getpid())).string();
  std::string text;
  for (const char* budget : {"10000", "60000"}) {
    fs::remove_all(profile);
    fs::create_directories(profile);
    const std::string dom = profile + "/dom.html";
    const std::string command =
        std::string(chromium) + " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
        profile + " --virtual-time-budget=" + budget + " --dump-dom 'file://" + fs::absolute(page).string() +
        "?" + query + "' >" + dom + " 2>" + profile + "/log";
    EXPECT_EQ(std::system(command.c_str()), 0) << testing::read_file(profile + "/log");
    text = testing::read_file(dom);
    if (text.find("data-done=\"1\"") != std::string::npos) break;
  }
  fs::remove_all(profile);
  return text;
}

struct PageRun {
  double t_final = NAN;
  std::vector<double> state;
  std::string error;
};

// The run of `solver` in #final-states: JSON written by JSON.stringify (numbers round-trip).
PageRun page_run(const std::string& dom, const std::string& solver) {
  PageRun r;
  const size_t begin = dom.find("id=\"final-states\"");
  if (begin == std::string::npos) return r;
  const std::string text = dom.substr(begin, dom.find("</pre>", begin) - begin);
  const size_t at = text.find("{\"solver\":\"" + solver + "\"");
  if (at == std::string::npos) return r;
  const std::string run = text.substr(at, text.find('}', at) - at);
  std::smatch m;
  if (std::regex_search(run, m, std::regex("\"error\":\"([^\"]*)\""))) r.error = m[1];
  if (std::regex_search(run, m, std::regex("\"t_final\":([^,}]+)"))) r.t_final = *parse_number(m[1]);
  if (std::regex_search(run, m, std::regex("\"final_state\":\\[([^\\]]*)\\]"))) {
    std::stringstream cells(m[1].str());
    for (std::string cell; std::getline(cells, cell, ',');) r.state.push_back(parse_number(cell).value_or(NAN));
  }
  return r;
}

// The last row of `solverlab run`'s CSV: t, then the state (then the energy, dropped).
std::vector<double> run_last_row(const std::string& scene, const std::string& solver, double dt, double t_end,
                                 int dim) {
  const std::string csv = "out/run-" + scene + "-" + solver + ".csv";
  const auto r = testing::run_cli("run " + scene + " --solver " + solver + " --dt " + format_number(dt) +
                                  " --t-end " + format_number(t_end) + " --every 1000000000 --out " + csv + " --force");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  const CsvTable table = read_csv(csv);
  if (table.rows.empty()) return {};
  std::vector<double> row;
  for (int j = 0; j <= dim; ++j) row.push_back(parse_number(table.rows.back()[j]).value_or(NAN));
  return row;
}

void expect_equal_runs(const std::string& dom, const std::string& scene, const std::string& solver, double dt,
                       double t_end) {
  const int dim = make_problem(scene)->dim();
  const PageRun page = page_run(dom, solver);
  ASSERT_TRUE(page.error.empty()) << scene << "/" << solver << ": the page says " << page.error;
  ASSERT_EQ(page.state.size(), size_t(dim)) << scene << "/" << solver << ": no final state in the page's DOM";
  const std::vector<double> native = run_last_row(scene, solver, dt, t_end, dim);
  ASSERT_EQ(native.size(), size_t(dim + 1));
  EXPECT_EQ(page.t_final, native[0]) << scene << "/" << solver;
  double scale = 0;
  for (int j = 0; j < dim; ++j) scale = std::max(scale, std::abs(native[1 + j]));
  for (int j = 0; j < dim; ++j)
    EXPECT_LE(std::abs(page.state[j] - native[1 + j]), 1e-12 * scale)
        << scene << "/" << solver << " component " << j << ": page " << format_number(page.state[j])
        << ", solverlab run " << format_number(native[1 + j]);
}

TEST(BrowserLab, KeplerEulerAndVelocityVerletMatchSolverlabRun) {
  SKIP_WITHOUT_LAB(page);
  // The report's helper writes the query the page reads.
  const std::string query = lab_query(LabLink{"kepler", {}, {"euler", "velocity-verlet"}, 0.01, 10});
  ASSERT_EQ(query, "scene=kepler&solvers=euler,velocity-verlet&dt=0.01&t_end=10");
  const std::string dom = page_dom(page, query);
  expect_equal_runs(dom, "kepler", "euler", 0.01, 10);
  expect_equal_runs(dom, "kepler", "velocity-verlet", 0.01, 10);
}

TEST(BrowserLab, AParameterFromTheQueryReachesTheRun) {
  SKIP_WITHOUT_LAB(page);
  // kepler's eccentricity from the query string: the final state must be that of
  // `solverlab run kepler --set eccentricity=0.5`, and differ from the default one's.
  const Parameters kepler = find_problem("kepler").parameters();
  ASSERT_TRUE(std::any_of(kepler.all().begin(), kepler.all().end(), [](const Parameter& p) { return p.name == "eccentricity"; }));
  const std::string dom = page_dom(page, lab_query(LabLink{"kepler", {{"eccentricity", "0.5"}}, {"rk4"}, 0.01, 2}));
  const PageRun run = page_run(dom, "rk4");
  ASSERT_EQ(run.state.size(), 4u) << dom.substr(0, 2000);
  const auto r = testing::run_cli("run kepler --set eccentricity=0.5 --solver rk4 --dt 0.01 --t-end 2 --every 1000000000 --out out/e.csv --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto last = read_csv("out/e.csv").rows.back();
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(run.state[j], *parse_number(last[1 + j]), 1e-12 * 2) << j;
  const std::vector<double> other = run_last_row("kepler", "rk4", 0.01, 2, 4);
  EXPECT_GT(std::abs(other[1] - run.state[0]), 1e-3) << "the default e gives the same state: e was not applied";
}

// The y tick labels of a plot, as the page's axis formatter wrote them (data-y-ticks).
std::vector<std::string> y_ticks(const std::string& dom, const std::string& plot) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex("id=\"" + plot + "\"[^>]*data-y-ticks=\"([^\"]*)\""))) return {};
  std::vector<std::string> ticks;
  std::stringstream words(m[1].str());
  for (std::string w; words >> w;) ticks.push_back(w);
  return ticks;
}

// A blow-up (euler and velocity-verlet above their limits on the 30-mass rope: errors past
// 1e20) must still leave both log axes labelled; uPlot 1.6 makes no ticks above 1e16, and
// with the range capped at 1e20 the energy axis had none.
TEST(BrowserLab, PlotsKeepTheirTickLabelsThroughABlowUp) {
  SKIP_WITHOUT_LAB(page);
  const std::string dom = page_dom(page, lab_query(LabLink{"rope-chain", {{"masses", "30"}}, {"euler", "rk4", "velocity-verlet"}, 0.004, 3}));
  ASSERT_NE(dom.find("data-done=\"1\""), std::string::npos);
  for (const char* plot : {"energy-plot", "error-plot"}) {
    const auto ticks = y_ticks(dom, plot);
    EXPECT_GE(ticks.size(), 3u) << plot << ": y tick labels '" << join_words(ticks) << "'";
    for (const auto& t : ticks) EXPECT_LE(*parse_number(t), 1e16) << plot << ": a tick above uPlot's range";
  }
}

class BrowserLabScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BrowserLabScene, ShowsItsParametersAndMatchesSolverlabRun) {
  SKIP_WITHOUT_LAB(page);
  const std::string scene = GetParam();
  const auto problem = make_problem(scene);
  // rk4 on every scene, and velocity-verlet where the scene is mechanical.
  std::vector<std::string> solvers = {"rk4"};
  if (problem->position_count() > 0) solvers.push_back("velocity-verlet");
  const double dt = 0.01, t_end = 1;
  const std::string dom = page_dom(page, lab_query(LabLink{scene, {}, solvers, dt, t_end}));
  const Parameters parameters = find_problem(scene).parameters();
  for (const auto& p : parameters.all())
    EXPECT_NE(dom.find("data-parameter=\"" + p.name + "\""), std::string::npos)
        << scene << ": no control for parameter " << p.name;
  for (const auto& s : solvers) expect_equal_runs(dom, scene, s, dt, t_end);
}

std::vector<std::string> scene_names() {
  std::vector<std::string> names;
  for (const auto& e : problem_registry()) names.push_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(BrowserLabScenes, BrowserLabScene, ::testing::ValuesIn(scene_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace solverlab
