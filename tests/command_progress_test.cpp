// Progress of the single commands (support/progress.h): `run`, `converge`, `stability` and
// `cheapest` draw a live line with an ETA on a terminal's stderr once their work has taken
// over two seconds (command_progress_delay); through a pipe, or with --quiet, nothing.
// The terminal is a pseudo-terminal (`script`, tests/cli_helpers.h). The long run is sized
// on this machine to outlast the delay (long_run).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "experiments/metrics/cheapest.h"
#include "experiments/metrics/convergence.h"
#include "experiments/metrics/stability.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

using testing::run_cli;
using testing::run_cli_on_terminal;

// Velocity-verlet steps of a 200-mass rope (1e5 per unit of time), the CSV, two rows, to a
// file. How many: enough for about 6 s on this machine, three times the delay before the line
// is drawn, timed on a calibration run through a pipe. A fixed count (1e6 steps) finished
// inside the delay on a fast or idle machine, and the test failed there.
std::string long_run(const std::string& out) {
  const std::string base = "run rope-chain --set masses=200 --solver velocity-verlet --dt 1e-5 "
                           "--every 100000000 --force --out ";
  static const double t_end = [&] {
    const auto start = std::chrono::steady_clock::now();
    run_cli(base + "calibrate.csv --t-end 1");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::clamp(std::ceil(6 / std::max(seconds, 1e-3)), 3.0, 300.0);
  }();
  return base + out + " --t-end " + std::to_string(int(t_end));
}
const std::regex kLine(R"(run: \d+/\d+ \(\d+%\), [0-9.]+ s elapsed, ETA \d+)");

TEST(CommandProgress, ALongRunOnATerminalShowsAnEta) {
  const auto tty = run_cli_on_terminal(long_run("tty.csv"));
  ASSERT_EQ(tty.exit_code, 0) << tty.out;
  EXPECT_TRUE(std::regex_search(tty.out, kLine)) << tty.out;
  EXPECT_NE(tty.out.find("(100%), "), std::string::npos) << "no final line: " << tty.out;
}

TEST(CommandProgress, APipeGetsNone) {
  const auto piped = run_cli(long_run("pipe.csv"));
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "") << "progress through a pipe";
}

TEST(CommandProgress, QuietOnATerminalGetsNone) {
  const auto quiet = run_cli_on_terminal(long_run("quiet.csv") + " --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("ETA"), std::string::npos) << quiet.out;
  EXPECT_EQ(quiet.out.find("run: "), std::string::npos) << quiet.out;
}

// Within the delay a terminal gets the results only; JSON on stdout stays clean.
TEST(CommandProgress, AShortCommandOnATerminalPrintsNoProgress) {
  const auto run = run_cli_on_terminal("run harmonic --solver rk4 --dt 0.1 --t-end 1 --out short.csv");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_EQ(run.out, "") << "a quick run printed progress";
  const auto json = run_cli_on_terminal("converge harmonic --solver rk4 --dts 0.1,0.05 --t-end 1 --format json");
  ASSERT_EQ(json.exit_code, 0) << json.out;
  EXPECT_EQ(json.out.find("converge: "), std::string::npos) << json.out;
  EXPECT_EQ(json.out.rfind("{", 0), 0u) << json.out;
}

// What a metric reports, call by call.
struct Reports {
  std::vector<long> done, total;
  ProgressReport report() {
    return [this](long d, long t, const std::string&) { done.push_back(d), total.push_back(t); };
  }
};

// Units done only grow, never past the total, and all are done at the end.
void expect_counts_up_to_done(const Reports& r) {
  ASSERT_GE(r.done.size(), 2u);
  for (size_t i = 0; i < r.done.size(); ++i) {
    EXPECT_LE(r.done[i], r.total[i]) << i;
    if (i > 0) {
      EXPECT_GE(r.done[i], r.done[i - 1]) << i;
    }
  }
  EXPECT_EQ(r.done.back(), r.total.back());
}

TEST(MetricProgress, ConvergeCountsTheStepsOfAllItsRuns) {
  Reports r;
  converge({"harmonic", {}, "rk4", {0.1, 0.01}, 10}, r.report());
  expect_counts_up_to_done(r);
  EXPECT_EQ(r.total.front(), 1100);  // 100 + 1000 steps, known from the start
  EXPECT_EQ(r.done.back(), 1100);
}

TEST(MetricProgress, StabilityCountsItsRuns) {
  Reports r;
  stability({"harmonic", {}, "rk4"}, r.report());
  expect_counts_up_to_done(r);
  for (size_t i = 0; i + 1 < r.done.size(); ++i) EXPECT_EQ(r.done[i], long(i)) << "one report per run";
  EXPECT_GT(r.done.back(), 10);  // the bisection alone takes 10 runs
}

TEST(MetricProgress, CheapestReportsEachRun) {
  CheapestRequest rq;
  rq.problem = "harmonic";
  rq.solver = "rk4";
  rq.t_end = 10;
  rq.target = 1e-6;
  Reports r;
  const Cheapest c = cheapest(rq, r.report());
  ASSERT_EQ(long(r.done.size()), c.runs + 1);  // each probe, then the timed answer
  for (size_t i = 0; i < r.done.size(); ++i) EXPECT_EQ(r.done[i], long(i));
}

}  // namespace
}  // namespace solverlab
