// The command line: bad input exits 2 with one line naming what is valid, before any
// work; `run` writes the CSV it promises.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

using testing::run_cli;

struct BadInput {
  const char* arguments;
  const char* message_part;  // what the one-line message must name
};

class CliRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliRejects, WithExitCode2AndOneLine) {
  testing::expect_usage_error(run_cli(GetParam().arguments), GetParam().message_part);
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, CliRejects,
    ::testing::Values(
        BadInput{"frobnicate", "valid: list, describe, run"},
        BadInput{"run nosuch --solver rk4 --dt 0.1 --t-end 1", "valid: harmonic, dahlquist"},
        BadInput{"describe nosuch", "valid: harmonic"},
        BadInput{"run harmonic --solver nosuch --dt 0.1 --t-end 1", "valid: euler, midpoint"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set nosuch=1", "valid: omega, x0, v0"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega=abc", "not a number"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega=-1", "valid: (0, 1e+06]"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega=nan", "not finite"},
        BadInput{"run harmonic --solver rk4:nosuch=1 --dt 0.1 --t-end 1", "valid: (none)"},
        BadInput{"run harmonic --solver backwind-euler:iterations=1.5 --dt 0.1 --t-end 1", "not an integer"},
        BadInput{"run harmonic --solver ab2:start=rk4 --dt 0.1 --t-end 1", "valid: midpoint|euler"},
        BadInput{"run harmonic --solver rk4 --dt 0 --t-end 1", "--dt must be a positive finite"},
        BadInput{"run harmonic --solver rk4 --dt -0.1 --t-end 1", "--dt must be a positive finite"},
        BadInput{"run harmonic --solver rk4 --dt nan --t-end 1", "--dt must be a positive finite"},
        BadInput{"run harmonic --solver rk4 --dt inf --t-end 1", "--dt must be a positive finite"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end -1", "--t-end must be a positive finite number"},
        BadInput{"run harmonic --solver rk4 --dt 0.3 --t-end 1", "--last-step=shorten"},
        BadInput{"run harmonic --solver rk4 --dt 1e-12 --t-end 1e3", "--max-steps"},
        BadInput{"run dahlquist --solver velocity-verlet --dt 0.1 --t-end 1", "needs a mechanical problem"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --bogus 3", "valid: --solver"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --out /nonexistent/dir/x.csv", "cannot write"}));

std::vector<std::vector<double>> parse_csv(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

TEST(CliRun, WritesHeaderEveryNthRowAndEndsExactlyAtT) {
  const auto r = run_cli("run harmonic --solver rk4 --dt 0.1 --t-end 1.05 --last-step=shorten --every 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = parse_csv(r.out, header);
  EXPECT_EQ(header, "t,x,v,energy");
  // steps 0, 4, 8 and the last (11th, shortened to 0.05)
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0][0], 0.0);
  EXPECT_NEAR(rows[1][0], 0.4, 1e-15);
  EXPECT_EQ(rows.back()[0], 1.05);
  // rk4's error at t = 1.05 is O(h^4) against x = cos t
  EXPECT_NEAR(rows.back()[1], std::cos(1.05), 1e-5);
  EXPECT_NEAR(rows.back()[3], 0.5 * rows.back()[1] * rows.back()[1] + 0.5 * rows.back()[2] * rows.back()[2], 1e-15);
}

TEST(CliRun, RefusesToOverwriteWithoutForce) {
  // The one absolute --out path of the CLI tests (the others are relative, as users type them).
  const std::string path = ::testing::TempDir() + "overwrite_" + std::to_string(::getpid()) + ".csv";
  { std::ofstream(path) << "keep me\n"; }
  const auto refused = run_cli("run harmonic --solver rk4 --dt 0.5 --t-end 1 --out " + path);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(testing::read_file(path), "keep me\n");
  const auto forced = run_cli("run harmonic --solver rk4 --dt 0.5 --t-end 1 --force --out " + path);
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(testing::read_file(path).substr(0, 13), "t,x,v,energy\n");
  std::remove(path.c_str());
}

TEST(CliRun, NoEnergyColumnForAProblemWithoutEnergy) {
  const auto r = run_cli("run dahlquist --solver euler --dt 0.5 --t-end 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "t,re,im");
}

TEST(CliRun, BlowUpIsARecordedResultNotACrash) {
  // Euler on omega = 10 at dt = 0.5 multiplies the energy by 1 + 25 = 26 per step.
  const std::string path = "blowup.csv";  // relative, in the test's working folder
  const auto r = run_cli("run harmonic --solver euler --dt 0.5 --t-end 400 --set omega=10 --out " + path);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("blow-up"), std::string::npos) << r.err;
  const std::string csv = testing::read_file(path);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  std::remove(path.c_str());
}

TEST(CliList, NamesEverySolverWithOrderAndCost) {
  const auto r = run_cli("list");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* line : {"euler                   hand-written  order=1  f/step=1",
                           "rk4                     hand-written  order=4  f/step=4",
                           "backwind-euler          hand-written  order=2  f/step=2"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line;
}

}  // namespace
}  // namespace solverlab
