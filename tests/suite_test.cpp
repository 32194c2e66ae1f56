// The suite as a whole: `suite --quick` writes every figure it lists (real PNGs, well-formed
// SVGs), every CSV with the header it promises, and an index.html whose every link and
// image resolves; results do not depend on --jobs or on sharding; without gnuplot the data
// and scripts are still written with one warning and exit code 4; the report opens in a
// headless browser (label `browser`, skipped without /usr/bin/chromium). Written over
// experiment_registry(), so every registered experiment is covered.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "experiments/experiment.h"
#include "support/interrupt.h"
#include "experiments/suite.h"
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

// The tables of one experiment as the report assembled them.
Tables tables_of(const std::string& dir, const Experiment& e) {
  Tables tables;
  for (const auto& entry : fs::directory_iterator(dir + "/" + e.name))
    if (entry.path().extension() == ".csv") {
      CsvTable t = read_csv(entry.path().string());
      tables[t.name] = t;
    }
  return tables;
}

TEST(SuiteQuick, FinishesWithExitCodeZero) {
  const auto& s = quick_suite();
  EXPECT_EQ(s.exit_code, 0) << s.err;
}

// The suite ran as a user runs it (a relative --out from its working folder): any figure
// not drawn shows here with gnuplot's own message.
TEST(SuiteQuick, IndexReportsNoFigureNotDrawn) {
  const auto& s = quick_suite();
  const std::string html = testing::read_file(s.dir + "/index.html");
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
      if (f.animation) {  // a GIF only (its frames: animations_test.cpp)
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

TEST(SuiteQuick, EveryLinkAndImageInIndexResolves) {
  const auto& s = quick_suite();
  const std::string html = testing::read_file(s.dir + "/index.html");
  ASSERT_FALSE(html.empty());
  EXPECT_NE(html.find("</html>"), std::string::npos);
  // The values of an attribute (` name="value"`), in order; std::regex would do but
  // draws a false -Wmaybe-uninitialized from libstdc++ 12 in sanitizer builds.
  auto values = [&](const std::string& name) {
    std::vector<std::string> found;
    const std::string key = " " + name + "=\"";
    for (size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
      const size_t start = at + key.size(), end = html.find('"', start);
      found.push_back(html.substr(start, end - start));
    }
    return found;
  };
  std::set<std::string> ids;
  for (const auto& id : values("id")) ids.insert(id);
  int links = 0;
  for (const char* attribute : {"href", "src"}) {
    for (const auto& target : values(attribute)) {
      ++links;
      if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0) continue;
      if (!target.empty() && target[0] == '#') {
        EXPECT_TRUE(ids.count(target.substr(1))) << "anchor " << target;
        continue;
      }
      EXPECT_TRUE(fs::is_regular_file(s.dir + "/" + target)) << target;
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

}  // namespace
}  // namespace solverlab
