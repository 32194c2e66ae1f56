// Progress for long work (issue 16, item 6): on a terminal one live line for the whole
// suite -- cases and then figures -- with done/total, percentage, elapsed time and an ETA;
// through a pipe one line per experiment; nothing with --quiet. The terminal is a real
// pseudo-terminal (`script`, util-linux), as a user's shell gives.
#include <gtest/gtest.h>

#include <regex>

#include "support/progress.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

using testing::read_file;
using testing::run_cli;

// The ETA is the mean time per finished unit times the units left.
TEST(ProgressLine, EtaIsTheMeanTimePerUnitTimesTheUnitsLeft) {
  EXPECT_EQ(ProgressLine::eta_text(10, 2, 6), "ETA 20 s");     // 5 s each, 4 left
  EXPECT_EQ(ProgressLine::eta_text(65, 1, 2), "ETA 1 min 5 s");
  EXPECT_EQ(ProgressLine::eta_text(3, 0, 5), "");              // nothing finished: no estimate
  EXPECT_EQ(ProgressLine::eta_text(3, 5, 5), "");              // all done
  EXPECT_EQ(ProgressLine::line("suite", 1, 4, 2.5, "energy"), "suite: 1/4 (25%), 2.5 s elapsed, ETA 8 s: energy");
}

const std::string kSuite = "suite --quick --only backwind-iterations,verlet-start --out out/progress_";

TEST(SuiteProgress, ATerminalGetsOneLiveLineWithAnEta) {
  const std::string log = testing::work_dir() + "/progress_pty.log";
  const std::string command = "script -qec \"" + std::string(SOLVERLAB_BINARY) + " " + kSuite +
                              "tty\" " + log + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_file(log);
  const std::string out = read_file(log);
  EXPECT_NE(out.find("\r\033[Ksuite: "), std::string::npos) << out;   // redrawn in place
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(suite: \d+/\d+ \(\d+%\), [0-9.]+ s elapsed, ETA \d+)"))) << out;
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
