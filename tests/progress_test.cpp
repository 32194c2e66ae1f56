// Progress for long work (support/progress.h): on a terminal one live line for the whole
// suite -- cases and then figures -- with done/total, percentage, elapsed time and an ETA;
// through a pipe one line per experiment; nothing with --quiet. The terminal is a real
// pseudo-terminal (`script`, util-linux), as a user's shell gives.
#include <gtest/gtest.h>

#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

#include "support/progress.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

using testing::run_cli;

// The ETA is the mean time per finished unit times the units left.
TEST(ProgressLine, EtaIsTheMeanTimePerUnitTimesTheUnitsLeft) {
  EXPECT_EQ(ProgressLine::eta_text(10, 2, 6), "ETA 20 s");     // 5 s each, 4 left
  EXPECT_EQ(ProgressLine::eta_text(65, 1, 2), "ETA 1 min 5 s");
  EXPECT_EQ(ProgressLine::eta_text(3, 0, 5), "");              // nothing finished: no estimate
  EXPECT_EQ(ProgressLine::eta_text(3, 5, 5), "");              // all done
  EXPECT_EQ(ProgressLine::line("suite", 1, 4, 2.5, "energy"), "suite: 1/4 (25%), 2.5 s elapsed, ETA 8 s: energy");
}

// std::cerr into a string while alive (the line is drawn on standard error).
struct CapturedStderr {
  std::ostringstream text;
  std::streambuf* saved = std::cerr.rdbuf(text.rdbuf());
  ~CapturedStderr() { std::cerr.rdbuf(saved); }
};

// Weighed units (the suite's cases by their recorded seconds, longest first): the ETA is
// elapsed / weight done x weight left. Two long cases of 10 s done of 20 s in all after
// 10 s: 10 s left, where counting the 2 of 10 cases alone would say 40 s.
TEST(ProgressLine, WeighedUnitsGiveTheEtaByWeight) {
  // The percentage is by weight too: 10 s of 20 s is half the work, though 2 of 10 cases.
  EXPECT_EQ(ProgressLine::line("suite", 2, 10, 10, "work-precision", 0, 10, 20),
            "suite: 2/10 (50%), 10.0 s elapsed, ETA 10 s: work-precision");
  EXPECT_EQ(ProgressLine::line("suite", 2, 10, 10, "work-precision"),
            "suite: 2/10 (20%), 10.0 s elapsed, ETA 40 s: work-precision");
  // The line object keeps the weights it is given.
  CapturedStderr captured;
  double now = 0;
  ProgressLine line("suite", 0, true, 0, [&] { return now; });
  line.add_total(3, 12.0);  // a 10 s case and two of 1 s
  now = 10;
  line.advance("long", 10.0);
  EXPECT_NE(captured.text.str().find("1/3 (83%), 10.0 s elapsed, ETA 2 s: long"), std::string::npos)  // 10/12
      << captured.text.str();
}

// Stages (the suite's cases, then its figures): each counted on its own, the percentage of
// the whole by weight. The figures' reserve, made before the cases start, is what they weigh
// when they come, so the whole is known from the start and the percentage never falls;
// without the reserve the figures join the total and it falls (the flip).
TEST(ProgressLine, AReservedStageKeepsTheWholeAndThePercentageNeverFalls) {
  for (const bool reserved : {true, false}) {
    SCOPED_TRACE(reserved ? "reserved" : "not reserved");
    CapturedStderr err;
    double now = 0;
    ProgressLine line("suite", 0, true, 0, [&] { return now; });
    line.stage("cases", 2, 8.0);  // two cases of 4 s
    if (reserved) line.reserve(2.0);  // the figures: 2 s expected
    now = 4, line.advance("a", 4.0);
    now = 8, line.advance("b", 4.0);
    const std::string after_cases = err.text.str();
    EXPECT_NE(after_cases.find(reserved ? "2/2 cases (80%)" : "2/2 cases (100%)"), std::string::npos) << after_cases;
    line.stage("figures", 4, 4 * 0.3);  // four figures, estimated 0.3 s each
    now = 9, line.advance("f1", 0.3);
    const std::string after_figure = err.text.str().substr(after_cases.size());
    // Reserved: each figure weighs 2 s / 4 of the whole 10 s (85%); not: 0.3 of 9.2 s (90%) after 100%.
    EXPECT_NE(after_figure.find(reserved ? "1/4 figures (85%)" : "1/4 figures (90%)"), std::string::npos)
        << after_figure;
  }
}

// A single command's line waits for its delay (command_progress_delay): nothing before,
// the line with an ETA after; a command done before the delay gets no final line either.
TEST(ProgressLine, DrawsNothingBeforeTheDelay) {
  double now = 100;
  const ProgressLine::Clock clock = [&] { return now; };
  CapturedStderr err;
  ProgressLine slow("run", 10, true, 2.0, clock);
  now = 101.9;
  slow.update(3, 10);
  EXPECT_EQ(err.text.str(), "") << "drawn before the delay";
  now = 102.1;
  slow.update(4, 10);
  EXPECT_EQ(err.text.str(), "\r\033[Krun: 4/10 (40%), 2.1 s elapsed, ETA 3 s");
  err.text.str("");
  ProgressLine quick("run", 10, true, 2.0, clock);
  now += 1;
  quick.update(10, 10);
  quick.finish();
  EXPECT_EQ(err.text.str(), "") << "a command done within the delay printed progress";
  ProgressLine suite("suite", 2, true, 0, clock);  // the suite's: no delay
  suite.advance("energy");
  EXPECT_NE(err.text.str().find("suite: 1/2 (50%)"), std::string::npos) << err.text.str();
}

// Work before the counting starts (the truth's reference run) is no part of the ETA.
TEST(ProgressLine, UncountedWorkIsLeftOutOfTheEta) {
  double now = 0;
  CapturedStderr err;
  ProgressLine p("converge", 0, true, 2.0, [&] { return now; });
  now = 3;
  p.update(0, 0, "the truth");
  EXPECT_EQ(err.text.str(), "\r\033[Kconverge: 3.0 s elapsed: the truth");
  now = 10;
  p.update(0, 100);  // the truth took 10 s
  now = 12;
  p.update(50, 100);
  EXPECT_NE(err.text.str().find("converge: 50/100 (50%), 12.0 s elapsed, ETA 2 s"), std::string::npos)
      << err.text.str();
}

// A long stretch without reports still gets its line once the delay is over: the ticker.
TEST(ProgressLine, TheTickerDrawsWithoutReports) {
  CapturedStderr err;
  ProgressLine p("run", 10, true, 0.2);
  p.update(1, 10, "one long unit");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  p.finish();
  EXPECT_NE(err.text.str().find("run: 1/10 (10%), 0."), std::string::npos) << err.text.str();
}

const std::string kSuite = "suite --quick --only backwind-iterations,verlet-start --out out/progress_";

TEST(SuiteProgress, ATerminalGetsOneLiveLineWithAnEta) {
  const auto tty = testing::run_cli_on_terminal(kSuite + "tty");
  ASSERT_EQ(tty.exit_code, 0) << tty.out;
  const std::string& out = tty.out;
  EXPECT_NE(out.find("\r\033[Ksuite: "), std::string::npos) << out;   // redrawn in place
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(suite: \d+/\d+ (cases|figures) \(\d+%\), [0-9.]+ s elapsed, ETA \d+)")))
      << out;
  // A line from the start, before any case is done (the ticker), with the cases' total.
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(suite: 0/\d+ cases \(0%\), 0\.\d s elapsed)"))) << out;
  // The percentage of the whole never falls, from the first case to the last figure.
  long last = -1;
  const std::regex percent(R"(\((\d+)%\))");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), percent); it != std::sregex_iterator(); ++it) {
    const long p = std::stol((*it)[1]);
    EXPECT_GE(p, last) << out;
    last = p;
  }
  EXPECT_NE(out.find(": drawing backwind-iterations/"), std::string::npos) << "the figures are not counted: " << out;
  EXPECT_NE(out.find("(100%)"), std::string::npos) << out;
  EXPECT_EQ(out.find("cases done"), std::string::npos) << "a terminal got the pipe's lines: " << out;
}

TEST(SuiteProgress, APipeGetsOneLinePerExperimentAndQuietNothing) {
  const auto piped = run_cli(kSuite + "pipe");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_NE(piped.err.find("backwind-iterations: "), std::string::npos) << piped.err;
  EXPECT_NE(piped.err.find(" cases done, "), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.find("ETA"), std::string::npos) << piped.err;
  const auto quiet = run_cli(kSuite + "quiet --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("cases done"), std::string::npos) << quiet.err;
}

}  // namespace
}  // namespace solverlab
