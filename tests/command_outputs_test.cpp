// The measuring commands as a user with a question of their own runs
// them. score puts each problem parameter in its own CSV column and spells a missing value
// NA and a boolean 1/0, as the suite's tables do; converge reports f-evaluations per point
// and sweeps an adaptive solver over tolerances; score, converge, stability and cheapest
// write --out files (relative paths, --force, nothing half-written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "support/csv.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_cli;

TEST(ScoreCsv, EveryParameterIsAColumnGnuplotCanRead) {
  const auto r = run_cli("score kepler --set eccentricity=0.3 --solver rk4 --dt 0.01 --periods 1 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = parse_csv(r.out, "score");
  ASSERT_EQ(t.rows.size(), 1u);
  const CsvRecord row = t.row(0);
  EXPECT_EQ(row.number("param.eccentricity"), 0.3);  // as set
  EXPECT_EQ(row.number("param.mu"), 1);              // a default
  EXPECT_EQ(row.number("param.softening"), 0);
  EXPECT_EQ(r.out.find('{'), std::string::npos) << "a JSON cell is left: " << r.out;
  EXPECT_EQ(t.column("params"), -1);
}

// The JSON keeps one object of parameters.
TEST(ScoreCsv, JsonKeepsTheParameterObject) {
  const auto r = run_cli("score kepler --set eccentricity=0.3 --solver rk4 --dt 0.01 --periods 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"params\":{\"mu\":1,\"eccentricity\":0.3,\"softening\":0}"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("param."), std::string::npos) << r.out;
}

// One spelling in every CSV: NA for a missing value (csv.h's missing_value, which the
// figure scripts declare to gnuplot), 1/0 for a boolean. Forward Euler on the oscillator
// multiplies the energy by 1 + (omega h)^2 per step: at dt = 1 over T = 100 that is 2^100,
// a blow-up, so that row's `stable` must flip to 0 and its error must be missing.
TEST(ScoreCsv, MissingIsNaAndBooleansAreOneOrZero) {
  const auto r = run_cli("score harmonic --solver euler --dt 1 --dt 0.01 --t-end 100 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = parse_csv(r.out, "score");
  ASSERT_EQ(t.rows.size(), 2u);
  const CsvRecord blown = t.row(0), fine = t.row(1);
  EXPECT_EQ(blown.text("stable"), "0");
  EXPECT_EQ(blown.text("final_error"), missing_value);
  EXPECT_NE(blown.text("blow_up_time"), missing_value);
  EXPECT_EQ(fine.text("stable"), "1");
  EXPECT_EQ(fine.text("truth_sufficient"), "1");
  EXPECT_EQ(fine.text("tol"), missing_value);  // a fixed-step run has no tolerance
  EXPECT_EQ(fine.text("failure"), missing_value);
  for (const auto& row : t.rows)
    for (const auto& cell : row) {
      EXPECT_FALSE(cell.empty() || cell == "true" || cell == "false") << r.out;
    }
}

TEST(CheapestCsv, MissingIsNaAndBooleansAreOneOrZero) {
  const auto r = run_cli("cheapest harmonic --target-error 1e-6 --solver rk4 --t-end 1 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable t = parse_csv(r.out, "cheapest");
  const CsvRecord row = t.row(0);
  EXPECT_EQ(row.text("met"), "1");
  EXPECT_EQ(row.text("tol"), missing_value);
}

// converge's f-evaluations are the solver's own count: rk4 makes 4 per step, T/dt steps.
TEST(ConvergeCli, ReportsFEvaluationsPerPoint) {
  const auto r = run_cli("converge harmonic --solver rk4 --dts 0.1,0.05,0.025 --t-end 1 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"f_evals\":[40,80,160]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"steps\":[10,20,40]"), std::string::npos) << r.out;
  const auto text = run_cli("converge harmonic --solver rk4 --dts 0.1,0.05 --t-end 1");
  EXPECT_NE(text.out.find("f-evals=40"), std::string::npos) << text.out;
}

// An adaptive solver over tolerances: each point is the run `score --tol` makes (same
// error, same f-evaluations), its mean step is T/steps, and tighter tolerances cost more.
TEST(ConvergeCli, SweepsAnAdaptiveSolverOverTolerances) {
  const auto r = run_cli("converge spring-pendulum --solver odeint-dopri5 --tols 1e-4,1e-7 --t-end 2 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"sweep\":\"tol\",\"tols\":[1e-04,1e-07]"), std::string::npos) << r.out;
  for (const char* tol : {"1e-4", "1e-7"}) {
    const auto s = run_cli(std::string("score spring-pendulum --solver odeint-dopri5 --tol ") + tol + " --t-end 2 --format csv");
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const CsvTable t = parse_csv(s.out, "score");
    const CsvRecord row = t.row(0);
    EXPECT_NE(r.out.find(row.text("final_error")), std::string::npos) << tol << ": " << r.out;
    EXPECT_NE(r.out.find(row.text("rhs_evals")), std::string::npos) << tol << ": " << r.out;
  }
  const auto text = run_cli("converge spring-pendulum --solver odeint-dopri5 --tols 1e-4,1e-7 --t-end 2");
  EXPECT_NE(text.out.find("tol=0.0001  mean dt="), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("error against tolerance: slope"), std::string::npos) << text.out;
}

TEST(ConvergeCli, StepsForAdaptiveAndTolerancesForFixedStepAreBadInput) {
  testing::expect_usage_error(run_cli("converge harmonic --solver odeint-dopri5 --dts 0.1,0.05 --t-end 1"),
                              "give at least 2 tolerances (--tols or --tol-range)");
  testing::expect_usage_error(run_cli("converge harmonic --solver rk4 --tols 1e-3,1e-6 --t-end 1"),
                              "give step sizes (--dts or --dt-range)");
  testing::expect_usage_error(run_cli("converge harmonic --solver odeint-dopri5 --tols 1e-3,2 --t-end 1"),
                              "--tols='1e-3,2': tol=2 must be in (0, 1]");
  testing::expect_usage_error(run_cli("converge harmonic --solver odeint-dopri5 --tol-range 1e-3:1e-6:4 --t-end 1"),
                              "--tol-range");
  testing::expect_usage_error(run_cli("converge harmonic --solver rk4 --dts 0.1,0.05 --tols 1e-3,1e-4 --t-end 1"),
                              "give one of --dts, --dt-range");
}

// Every measuring command writes --out where the user said (a relative path), refuses to
// overwrite without --force (exit 2, the file untouched), and overwrites with it.
class OutOption : public ::testing::TestWithParam<const char*> {};

TEST_P(OutOption, RelativeOutForceAndNoOverwrite) {
  const std::string command = GetParam();
  const std::string dir = "out/outopt_" + command.substr(0, command.find(' '));
  fs::create_directories(dir);
  const std::string path = dir + "/result.txt";
  const auto first = run_cli(command + " --out " + path);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_TRUE(first.out.empty()) << first.out;
  const std::string written = read_file(path);
  EXPECT_FALSE(written.empty());
  const auto stdout_run = run_cli(command);
  EXPECT_EQ(written.substr(0, 20), stdout_run.out.substr(0, 20)) << "the file is not what standard output gets";
  const auto again = run_cli(command + " --out " + path);
  testing::expect_usage_error(again, "--force");
  EXPECT_EQ(read_file(path), written);
  EXPECT_EQ(run_cli(command + " --out " + path + " --force").exit_code, 0);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

INSTANTIATE_TEST_SUITE_P(
    Commands, OutOption,
    ::testing::Values("score harmonic --solver rk4 --dt 0.5 --t-end 1",
                      "converge harmonic --solver rk4 --dts 0.5,0.25 --t-end 1",
                      "stability harmonic --solver rk4 --steps 200",
                      "cheapest harmonic --target-error 1e-3 --solver rk4 --t-end 1"),
    [](const auto& info) {
      const std::string c = info.param;
      return c.substr(0, c.find(' '));
    });

}  // namespace
}  // namespace solverlab
