// The suite as a whole: `suite --quick` writes every figure it lists (real PNGs, well-formed
// SVGs), every CSV with the header it promises, and an index.html whose every link and
// image resolves; results do not depend on --jobs or on sharding; without gnuplot the data
// and scripts are still written with one warning and exit code 4; the report opens in a
// headless browser (label `browser`, skipped without /usr/bin/chromium). Written over
// experiment_registry(), so every registered experiment is covered.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "experiments/experiment.h"
#include "support/interrupt.h"
#include "experiments/suite.h"
#include "reports/figure_gnuplot.h"
#include "reports/report.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;
using testing::SuiteOutput;

// The whole quick suite, run once per build and shared by the tests that need it.
const SuiteOutput& quick_suite() {
  static const SuiteOutput r = testing::cached_suite("quick", "--quick");
  return r;
}

using testing::tables_of;

TEST(SuiteQuick, FinishesWithExitCodeZero) {
  const auto& s = quick_suite();
  EXPECT_EQ(s.exit_code, 0) << s.err;
}

// The suite ran as a user runs it (a relative --out from its working folder): any figure
// not drawn shows here with gnuplot's own message.
TEST(SuiteQuick, IndexReportsNoFigureNotDrawn) {
  const auto& s = quick_suite();
  const std::string html = testing::report_html(s.dir);
  ASSERT_FALSE(html.empty());
  const auto at = html.find("not drawn");
  EXPECT_EQ(at, std::string::npos) << html.substr(at == std::string::npos ? 0 : at, 600) << "\n" << s.err;
}

TEST(SuiteQuick, DrawsEveryFigureAsARealPngAndAWellFormedSvg) {
  const auto& s = quick_suite();
  int figures = 0;
  for (const auto& e : experiment_registry()) {
    for (const auto& f : e.figures(tables_of(s.dir, e))) {
      ++figures;
      const std::string base = s.dir + "/" + e.name + "/" + f.name;
      EXPECT_TRUE(fs::exists(base + ".gp")) << base;
      EXPECT_FALSE(f.title.empty() || f.caption.empty()) << base;
      if (is_animation(f)) {  // a GIF only (its frames: animations_test.cpp)
        ASSERT_TRUE(fs::exists(base + ".gif")) << base;
        EXPECT_EQ(testing::read_file(base + ".gif").substr(0, 6), "GIF89a") << base;
        EXPECT_FALSE(fs::exists(base + ".png") || fs::exists(base + ".svg")) << base;
        continue;
      }
      ASSERT_TRUE(fs::exists(base + ".png")) << base;
      EXPECT_GT(fs::file_size(base + ".png"), 0u) << base;
      EXPECT_TRUE(testing::is_png(base + ".png")) << base << ".png lacks the PNG signature";
      ASSERT_TRUE(fs::exists(base + ".svg")) << base;
      EXPECT_EQ(testing::xml_problem(testing::read_file(base + ".svg")), "") << base << ".svg";
    }
  }
  EXPECT_GT(figures, 0);
}

TEST(SuiteQuick, EveryCsvHasTheHeaderItPromisesAndNoNonFiniteValue) {
  const auto& s = quick_suite();
  SuiteConfig config;
  config.quick = true;
  std::set<std::string> checked;
  for (const auto& lc : list_cases(config, {})) {
    // The solverlab binary wrote the suite; this process also has the solvers that
    // solver_registration_test registers at run time (all named "registered-..."), which
    // the binary does not know.
    if (lc.item.id.find("/registered-") != std::string::npos) continue;
    const CsvTable part = read_csv(s.dir + "/" + case_path(lc.item.id));  // throws if malformed
    EXPECT_EQ(part.header, lc.item.header) << lc.item.id;
    const std::string table = s.dir + "/" + lc.experiment->name + "/" + lc.item.table + ".csv";
    if (!checked.insert(table).second) continue;
    const CsvTable t = read_csv(table);
    EXPECT_EQ(t.header, lc.item.header) << table;
    for (const auto& row : t.rows)
      for (const auto& field : row)
        EXPECT_TRUE(field != "nan" && field != "-nan" && field != "inf" && field != "-inf")
            << table << ": '" << field << "' written as data (use csv_number)";
  }
  EXPECT_FALSE(checked.empty());
}

// Every page of the report (reports/pages.h): each link and image resolves, from the page's
// own folder, to a file inside the report folder (a report copied elsewhere still reads),
// and each anchor to an id of the page it names.
TEST(SuiteQuick, EveryLinkAndImageOfEveryPageResolves) {
  const auto& s = quick_suite();
  const auto pages = testing::report_pages(s.dir);
  ASSERT_GT(pages.size(), experiment_registry().size()) << "one page per experiment, the index and the cards";
  // The values of an attribute (` name="value"`), in order; std::regex would do but
  // draws a false -Wmaybe-uninitialized from libstdc++ 12 in sanitizer builds.
  auto values = [](const std::string& html, const std::string& name) {
    std::vector<std::string> found;
    const std::string key = " " + name + "=\"";
    for (size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
      const size_t start = at + key.size(), end = html.find('"', start);
      found.push_back(html.substr(start, end - start));
    }
    return found;
  };
  std::map<std::string, std::set<std::string>> ids;  // page -> its ids
  for (const auto& page : pages)
    for (const auto& id : values(testing::read_file(s.dir + "/" + page), "id")) ids[page].insert(id);
  int links = 0;
  for (const auto& page : pages) {
    SCOPED_TRACE(page);
    const std::string html = testing::read_file(s.dir + "/" + page);
    EXPECT_NE(html.find("</html>"), std::string::npos);
    EXPECT_NE(html.find("<nav class=\"bar\">"), std::string::npos) << "every page has the bar";
    const fs::path folder = fs::path(page).parent_path();
    for (const char* attribute : {"href", "src"}) {
      for (const auto& target : values(html, attribute)) {
        ++links;
        if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0) continue;
        const size_t hash = target.find('#');
        const std::string file = target.substr(0, hash);
        const std::string in_report = file.empty() ? page : (folder / file).lexically_normal().string();
        EXPECT_NE(in_report.rfind("..", 0), 0u) << target << " leaves the report folder";
        EXPECT_TRUE(fs::is_regular_file(s.dir + "/" + in_report)) << target;
        if (hash != std::string::npos) {
          EXPECT_TRUE(ids[in_report].count(target.substr(hash + 1))) << "anchor " << target;
        }
      }
    }
  }
  EXPECT_GT(links, 0);
  EXPECT_TRUE(fs::exists(s.dir + "/report.md"));
}

TEST(SuiteQuick, LeavesNoTemporaryFiles) {
  for (const auto& f : testing::files_under(quick_suite().dir)) EXPECT_FALSE(is_temporary_name(f)) << f;
}

TEST(SuiteReproducible, SameCsvsWithOneJobAndTwo) {
  const auto& one = testing::convergence_reference();
  const auto two = testing::cached_suite("convergence-jobs2", "--quick --only convergence --jobs 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const auto tables = testing::data_tables(one.dir);
  EXPECT_FALSE(tables.empty());
  EXPECT_EQ(tables, testing::data_tables(two.dir));
}

std::vector<SuiteOutput> shards() {
  std::vector<SuiteOutput> all;
  for (int i = 1; i <= 3; ++i)
    all.push_back(testing::cached_suite("convergence-shard" + std::to_string(i),
                                        "--quick --only convergence --jobs 1 --shard " + std::to_string(i) + "/3"));
  return all;
}

TEST(SuiteShards, ThreeMergedShardsEqualTheUnshardedSuite) {
  const auto parts = shards();
  for (const auto& p : parts) ASSERT_EQ(p.exit_code, 0) << p.err;
  const std::string merged = testing::fresh_dir("merged");
  const auto r = testing::run_cli("report --from " + parts[0].dir + " " + parts[1].dir + " " + parts[2].dir +
                                  " --out " + merged + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::data_tables(merged), testing::data_tables(testing::convergence_reference().dir));
}

TEST(SuiteShards, AMissingOrRepeatedShardIsRefused) {
  const auto parts = shards();
  auto r = testing::run_cli("report --from " + parts[0].dir + " " + parts[1].dir + " --out " +
                            testing::fresh_dir("partial"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing shard(s) 3 of 3"), std::string::npos) << r.err;
  r = testing::run_cli("report --from " + parts[0].dir + " " + parts[0].dir + " " + parts[1].dir +
                       " --out " + testing::fresh_dir("twice"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is given twice"), std::string::npos) << r.err;
  r = testing::run_cli("report --from " + parts[0].dir + " " + quick_suite().dir + " --out " +
                       testing::fresh_dir("mixed"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not a shard of the same suite"), std::string::npos) << r.err;
}

TEST(SuiteWithoutGnuplot, WritesDataAndScriptsWarnsOnceAndExits4) {
  const std::string out = testing::fresh_dir("nognuplot");
  const auto r = testing::run_with_path("/nonexistent", "suite --quick --only convergence --force --out " + out);
  EXPECT_EQ(r.exit_code, exit_figures_missing) << r.err;
  const std::string warning = "gnuplot not found on PATH";
  const auto first = r.err.find(warning);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(warning, first + 1), std::string::npos) << "warned more than once:\n" << r.err;
  EXPECT_EQ(testing::data_tables(out), testing::data_tables(testing::convergence_reference().dir));
  const Experiment& e = find_experiment("convergence");
  for (const auto& f : e.figures(tables_of(out, e))) {
    EXPECT_TRUE(fs::exists(out + "/convergence/" + f.name + ".gp")) << f.name;
    EXPECT_FALSE(fs::exists(out + "/convergence/" + f.name + ".png")) << f.name;
  }
  EXPECT_TRUE(fs::exists(out + "/index.html"));
}

// Opens the report in headless Chromium and keeps the screenshot beside the cached suite
// (build/<preset>/tests/suite_cache/index-screenshot.png) for a person to look at.
TEST(BrowserReport, OpensInHeadlessChromium) {
  const char* chromium = "/usr/bin/chromium";
  if (::access(chromium, X_OK) != 0) GTEST_SKIP() << chromium << " is not installed";
  const auto& s = quick_suite();
  const std::string profile = testing::fresh_dir("chromium_profile");
  const std::string shot = std::string(SOLVERLAB_TEST_CACHE) + "/index-screenshot.png";
  fs::remove(shot);
  const std::string command =
      std::string(chromium) + " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
      profile + " --screenshot=" + shot + " --window-size=1280,4000 file://" +
      fs::absolute(s.dir + "/index.html").string() + " >" + profile + "/log 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << testing::read_file(profile + "/log");
  ASSERT_TRUE(fs::exists(shot)) << testing::read_file(profile + "/log");
  EXPECT_TRUE(testing::is_png(shot));
  EXPECT_GT(fs::file_size(shot), 20000u) << "a blank page compresses to a few kB";
  fs::remove_all(profile);
}

// The height a page may have: 15 screens of a 1280 x 800 window.
constexpr int kScreen = 800, kScreensPerPage = 15;

// Every page of the quick suite's report, opened in headless Chromium at 1280 px wide, inside
// one harness page (frames of file:// pages, read with --allow-file-access-from-files): its
// height is at most 15 screens, its rendered text shows no TeX (no dollar sign, no \frac,
// \mathbf, \text or other backslash command), every image has loaded, and no table is wider
// than its place on the page.
TEST(BrowserReport, EveryPageFitsShowsNoTexAndLoadsEveryImage) {
  const char* chromium = "/usr/bin/chromium";
  if (::access(chromium, X_OK) != 0) GTEST_SKIP() << chromium << " is not installed";
  const auto& s = quick_suite();
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string dir = fs::absolute(s.dir).string();
  const auto pages = testing::report_pages(s.dir);
  ASSERT_GT(pages.size(), experiment_registry().size());
  const std::string work = fs::absolute(testing::fresh_dir("browser_pages")).string();
  std::ofstream harness(work + "/harness.html");
  harness << "<!doctype html><html><body>";
  for (const auto& p : pages)
    harness << "<iframe src=\"file://" << dir << "/" << p << "\" width=\"1280\" height=\"" << kScreen << "\"></iframe>";
  harness << R"(<script>window.addEventListener('load',function(){var out=[];
document.querySelectorAll('iframe').forEach(function(f){var d=f.contentDocument;var name=f.src.substr(f.src.indexOf('://')+3);
if(!d||!d.body){out.push(name+' unreadable');return;}
var bad=0;for(var i=0;i<d.images.length;i++){var m=d.images[i];if(!(m.complete&&m.naturalWidth>0))bad++;}
var t=d.body.innerText,tex=/\$|\\[a-zA-Z]+/.exec(t);var wide=0;
d.querySelectorAll('table').forEach(function(tb){if(tb.scrollWidth>tb.parentElement.clientWidth+1)wide++;});
out.push(name+'|'+d.documentElement.scrollHeight+'|'+d.images.length+'|'+bad+'|'+wide+'|'+(tex?t.substr(Math.max(0,tex.index-30),70).replace(/\s+/g,' '):''));});
var p=document.createElement('pre');p.id='result';p.textContent=out.join('\n');document.body.appendChild(p);});</script></body></html>)";
  harness.close();
  const std::string dom = work + "/dom.html";
  const std::string command = std::string(chromium) +
                              " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                              "--disable-background-networking --disable-component-update --disable-sync "
                              "--allow-file-access-from-files --virtual-time-budget=10000 --user-data-dir=" +
                              work + "/profile --dump-dom file://" + work + "/harness.html >" + dom + " 2>" + work +
                              "/log";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_file(work + "/log");
  const std::string out = testing::read_file(dom);
  const size_t at = out.find("<pre id=\"result\">");
  ASSERT_NE(at, std::string::npos) << out.substr(0, 2000);
  std::istringstream lines(out.substr(at + 17, out.find("</pre>", at) - at - 17));
  size_t seen = 0;
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, '|');) f.push_back(x);
    ASSERT_GE(f.size(), 5u) << line;
    SCOPED_TRACE(f[0]);
    ++seen;
    EXPECT_LE(std::stoi(f[1]), kScreen * kScreensPerPage) << "page height in px";
    EXPECT_EQ(f[3], "0") << "images not loaded, of " << f[2];
    EXPECT_EQ(f[4], "0") << "tables wider than the page";
    EXPECT_TRUE(f.size() == 5 || f[5].empty()) << "raw TeX in the text: " << f[5];
  }
  EXPECT_EQ(seen, pages.size()) << "every page measured";
}

}  // namespace
}  // namespace solverlab
