// Bad input is refused with exit code 2 and one line naming what is valid,
// before any work; numerical and library failures are results; report --from names the
// file and line of anything truncated or malformed; a failing gnuplot is reported per
// figure and the data stay. (Kill tests: interrupt_test.cpp; suite-wide checks: suite_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/csv.h"
#include "support/interrupt.h"
#include "tests/cli_helpers.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

using testing::run_cli;
namespace fs = std::filesystem;

struct BadInput {
  const char* arguments;
  const char* message_part;
};

class Refuses : public ::testing::TestWithParam<BadInput> {};

TEST_P(Refuses, WithExitCode2AndOneLineBeforeAnyWork) {
  testing::expect_usage_error(run_cli(GetParam().arguments), GetParam().message_part);
}

const std::string no_dir = "/nonexistent_solverlab_dir/x";

INSTANTIATE_TEST_SUITE_P(
    StepAndHorizon, Refuses,
    ::testing::Values(
        BadInput{"run harmonic --solver rk4 --dt 2 --t-end 1", "--dt=2 is longer than --t-end=1"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 0", "--t-end must be a positive finite"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end inf", "--t-end must be a positive finite"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end nan", "--t-end must be a positive finite"},
        BadInput{"run harmonic --solver odeint-dopri5 --tol 1e-6 --dt 5 --t-end 1", "longer than --t-end"},
        BadInput{"run harmonic --solver rk4 --dt 1e-9 --t-end 2", "exceeds the step budget of 1000000000"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --max-steps 5", "exceeds the step budget of 5"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --max-steps 0", "--max-steps='0' must be an integer >= 1"},
        BadInput{"score harmonic --solver rk4 --dt 2 --t-end 1", "longer than --t-end"},
        BadInput{"score harmonic --solver rk4 --dt 1e-12 --t-end 1e3", "--max-steps"},
        BadInput{"score harmonic --solver rk4 --dt abc --t-end 1", "not a number"},
        BadInput{"score harmonic --solver odeint-dopri5 --tol 1e-6 --t-end -1", "--t-end must be a positive finite"},
        BadInput{"converge harmonic --solver rk4 --dts 0,0.1 --t-end 1", "--dts='0,0.1': 0 must be a positive finite"},
        BadInput{"converge harmonic --solver rk4 --dts -0.1,0.1 --t-end 1", "--dts='-0.1,0.1': -0.1 must be a positive"},
        BadInput{"converge harmonic --solver rk4 --dts 0.1,nan --t-end 1", "--dts='0.1,nan': nan must be a positive"},
        BadInput{"converge harmonic --solver rk4 --dts 0.1,0.1 --t-end 1", "gives 0.1 twice"},
        BadInput{"converge harmonic --solver rk4 --dt-range 0.01:10:3 --t-end 1", "--dt-range='0.01:10:3': dt=10 is longer"},
        BadInput{"converge harmonic --solver odeint-dopri5 --tol-range 1e-20:1e2:3 --t-end 1",
                 "--tol-range='1e-20:1e2:3': tol=100 must be in (0, 1]"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --every 99999999999999999999", "is too large: at most"},
        BadInput{"run harmonic --solver rk4 --dt 1e-320 --t-end 2", "give --dt=2e-09 or longer"},
        BadInput{"run kepler --solver euler --dt 0.01 --periods 1e300", "or longer"},
        BadInput{"stability harmonic --solver rk4 --steps 1e12", "give --steps=2000"},
        BadInput{"converge harmonic --solver rk4 --dts 0.1,3 --t-end 1", "longer than --t-end"},
        BadInput{"stability harmonic --solver rk4 --steps 10", "--steps='10' must be an integer >= 100"}));

INSTANTIATE_TEST_SUITE_P(
    NamesGivenTwiceOrEmpty, Refuses,
    ::testing::Values(
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega=1 --set omega=2", "--set omega given twice"},
        BadInput{"run harmonic --solver implicit-euler:max_iterations=2,max_iterations=3 --dt 0.1 --t-end 1",
                 "gives max_iterations twice"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --out ''", "--out is empty"},
        BadInput{"score harmonic --solver rk4 --dt 0.1 --t-end 1 --repeat 1e9", "is too large: at most 1000"},
        BadInput{"score harmonic --solver rk4 --solver odeint-dopri5 --dt 0.1 --t-end 1", "is adaptive: give --tol"}));

INSTANTIATE_TEST_SUITE_P(
    Tolerance, Refuses,
    ::testing::Values(
        BadInput{"run harmonic --solver odeint-dopri5 --tol 0 --t-end 1", "--tol must be a finite number > 0"},
        BadInput{"run harmonic --solver odeint-dopri5 --tol -1e-6 --t-end 1", "--tol must be a finite number > 0"},
        BadInput{"run harmonic --solver odeint-dopri5 --tol inf --t-end 1", "--tol must be a finite number > 0"},
        BadInput{"run harmonic --solver rk4 --tol 1e-6 --t-end 1", "fixed-step"},
        BadInput{"score harmonic --solver odeint-dopri5 --tol 0 --t-end 1", "--tol must be in (0, 1]"},
        BadInput{"score harmonic --solver gsl-rk8pd --tol -1 --t-end 1", "--tol must be in (0, 1]"},
        BadInput{"score harmonic --solver odeint-dopri5 --tol nan --t-end 1", "--tol must be in (0, 1]"},
        BadInput{"score harmonic --solver odeint-dopri5:rtol=0 --dt 0.1 --t-end 1", "out of range; valid: (0, 1]"}));

INSTANTIATE_TEST_SUITE_P(
    NamesAndValues, Refuses,
    ::testing::Values(
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega=inf", "not finite; valid: (0, 1e+06]"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega=1e7", "out of range; valid: (0, 1e+06]"},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --set omega", "expected name=value"},
        BadInput{"run harmonic --solver rk4: --dt 0.1 --t-end 1", "expected name=value for solver rk4"},
        BadInput{"run harmonic --solver 'gsl-rk8pd:rtol=1e-6,bogus=2' --tol 1e-3 --t-end 1", "valid: rtol, atol"},
        BadInput{"score nosuch --solver rk4 --dt 0.1 --t-end 1", "valid: harmonic"},
        BadInput{"score harmonic --solver rk4 --dt 0.1 --t-end 1 --format xml", "valid: json, csv"},
        BadInput{"suite --quick --only nosuch --out /tmp/unused", "unknown experiment 'nosuch'; valid: convergence"},
        BadInput{"suite --quick --only convergence,nosuch --out /tmp/unused", "unknown experiment 'nosuch'"},
        BadInput{"suite --quick --jobs 0 --out /tmp/unused", "--jobs='0' must be an integer >= 1"},
        BadInput{"suite --quick --jobs 1.5 --out /tmp/unused", "must be an integer"},
        BadInput{"suite --quick --shard 4/3 --out /tmp/unused", "must be I/N with 1 <= I <= N"},
        BadInput{"suite --quick --shard 0/3 --out /tmp/unused", "must be I/N"},
        BadInput{"suite --quick --shard 1/3x --out /tmp/unused", "must be I/N"},
        BadInput{"suite --quick", "--out is required"},
        BadInput{"suite --quick --out /tmp/unused --bogus", "unknown option --bogus; valid: --only"},
        BadInput{"suite --quick --out /tmp/unused --jbos 2", "unknown option --jbos; did you mean --jobs? valid: --only"},
        BadInput{"report", "--from is required"}));

// Output folders: these need a folder prepared by the test, so they are not in the table.
void expect_refused(const testing::CliResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

TEST(Folders, SuiteRefusesAnUnwritableOrUncreatableOutput) {
  // Under a plain file nothing can be created, not even by root.
  const std::string file = testing::fresh_dir("plainfile") + "/file";
  std::ofstream(file) << "x\n";
  expect_refused(run_cli("suite --quick --only convergence --out " + file),
                 "cannot create or write the output folder");
  expect_refused(run_cli("suite --quick --only convergence --out " + file + "/sub"),
                 "cannot create or write the output folder");
  EXPECT_EQ(testing::read_file(file), "x\n");
  if (::geteuid() != 0) {  // root may write anywhere
    const std::string ro = testing::fresh_dir("readonly");
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    expect_refused(run_cli("suite --quick --only convergence --out " + ro), "cannot create or write");
  }
}

TEST(Folders, SuiteRefusesToOverwriteAResultWithoutForce) {
  const std::string dir = testing::fresh_dir("overwrite");
  std::ofstream(dir + "/suite.manifest") << "solverlab-suite 1\n";
  expect_refused(run_cli("suite --quick --only convergence --out " + dir), "pass --force to overwrite");
  EXPECT_EQ(testing::read_file(dir + "/suite.manifest"), "solverlab-suite 1\n");  // untouched
}

TEST(Folders, ReportRefusesAFolderThatIsNotASuitesOutput) {
  const std::string dir = testing::fresh_dir("notasuite");
  expect_refused(run_cli("report --from " + dir), "is not a suite output folder (no suite.manifest)");
  std::ofstream(dir + "/suite.manifest") << "something else\n";
  expect_refused(run_cli("report --from " + dir), "suite.manifest:1: not a solverlab suite manifest");
  expect_refused(run_cli("report --from " + no_dir), "is not a suite output folder");
}

// A copy of the quick convergence suite, to damage.
std::string copy_of_reference(const std::string& name) {
  const auto& reference = testing::convergence_reference();
  const std::string dir = testing::fresh_dir(name);
  fs::copy(reference.dir, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return dir;
}

std::string first_case_file(const std::string& dir) {
  for (const auto& f : testing::files_under(dir + "/cases"))
    if (f.size() > 4 && f.substr(f.size() - 4) == ".csv") return dir + "/cases/" + f;
  return "";
}

TEST(Folders, ReportNamesTheFileAndLineOfATruncatedCsv) {
  const std::string dir = copy_of_reference("truncated");
  const std::string path = first_case_file(dir);
  ASSERT_FALSE(path.empty());
  const std::string text = testing::read_file(path);
  const int lines = int(std::count(text.begin(), text.end(), '\n'));
  ASSERT_GE(lines, 2);
  // Cut the last line in half, as a killed writer would without the atomic rename.
  const auto last = text.rfind('\n', text.size() - 2);
  std::ofstream(path, std::ios::trunc) << text.substr(0, last + 1 + (text.size() - last) / 2);
  expect_refused(run_cli("report --from " + dir + " --out " + dir + "/r"),
                 path + ":" + std::to_string(lines) + ": last line has no newline");
}

TEST(Folders, ReportNamesTheFileAndLineOfAMalformedRow) {
  const std::string dir = copy_of_reference("malformed");
  const std::string path = first_case_file(dir);
  const std::string text = testing::read_file(path);
  const int lines = int(std::count(text.begin(), text.end(), '\n'));
  std::ofstream(path, std::ios::app) << "1,2\n";
  expect_refused(run_cli("report --from " + dir + " --out " + dir + "/r"),
                 path + ":" + std::to_string(lines + 1) + ": 2 fields where the header has");
  std::ofstream(path, std::ios::trunc) << text << "\"unterminated,1\n";
  expect_refused(run_cli("report --from " + dir + " --out " + dir + "/r"), path + ":");
  std::ofstream(path, std::ios::trunc) << "";
  expect_refused(run_cli("report --from " + dir + " --out " + dir + "/r"), path + ": empty file");
  std::ofstream(path, std::ios::trunc) << "wrong,header\n";
  expect_refused(run_cli("report --from " + dir + " --out " + dir + "/r"), path + ":1: header differs");
}

TEST(Folders, ReportNamesAMissingCaseFileAndATruncatedManifest) {
  const std::string dir = copy_of_reference("missingcase");
  const std::string path = first_case_file(dir);
  fs::remove(path);
  expect_refused(run_cli("report --from " + dir + " --out " + dir + "/r"),
                 "missing case file '" + path + "'");
  const std::string manifest = testing::read_file(dir + "/suite.manifest");
  std::ofstream(dir + "/suite.manifest", std::ios::trunc)
      << manifest.substr(0, manifest.rfind('\n', manifest.size() - 2) + 1);
  expect_refused(run_cli("report --from " + dir + " --force"), "suite.manifest: truncated");
}

TEST(Folders, ReportRefusesToOverwriteAnotherFoldersReportWithoutForce) {
  const auto& reference = testing::convergence_reference();
  const std::string out = testing::fresh_dir("reportout");
  std::ofstream(out + "/index.html") << "<html></html>\n";
  expect_refused(run_cli("report --from " + reference.dir + " --out " + out),
                 "already holds index.html; pass --force");
  EXPECT_EQ(testing::read_file(out + "/index.html"), "<html></html>\n");
  const auto forced = run_cli("report --from " + reference.dir + " --out " + out + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
}

// A gnuplot that fails on every script: each figure is reported, the data, scripts and
// report are written, and the exit code is exit_figures_missing (4).
TEST(Figures, AFailingGnuplotIsReportedPerFigureAndTheDataStay) {
  const auto& reference = testing::convergence_reference();
  const std::string bin = testing::fresh_dir("fakegnuplot"), out = testing::fresh_dir("failingplots");
  std::ofstream(bin + "/gnuplot") << "#!/bin/sh\necho 'line 1: simulated failure' >&2\nexit 1\n";
  fs::permissions(bin + "/gnuplot", fs::perms::owner_all);
  const auto r = testing::run_with_path(bin + ":/usr/bin:/bin",
                                        "report --from " + reference.dir + " --out " + out + " --force");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  int figures = 0;
  for (const auto& f : testing::files_under(out + "/convergence")) {
    if (f.size() > 3 && f.substr(f.size() - 3) == ".gp") {
      ++figures;
      const std::string name = f.substr(0, f.size() - 3);
      EXPECT_NE(r.err.find("figure convergence/" + name + " not drawn"), std::string::npos) << name;
      EXPECT_FALSE(fs::exists(out + "/convergence/" + name + ".png")) << name;
    }
    EXPECT_FALSE(is_temporary_name(f)) << f;
  }
  EXPECT_GT(figures, 0);
  EXPECT_NE(r.err.find("simulated failure"), std::string::npos) << "gnuplot's reason is passed on";
  EXPECT_EQ(testing::data_tables(out), testing::data_tables(reference.dir));
  EXPECT_NE(testing::report_html(out).find("Figure not drawn"), std::string::npos);
}

// Numerical failure is a result: Newton's failure is the run's recorded failure (exit 3),
// and the CSV ends at the last finite state with no NaN or infinity in it.
TEST(Failures, NewtonFailureIsRecordedWithItsReason) {
  const std::string path = testing::fresh_dir("newton") + "/run.csv";
  const auto r = run_cli("run kepler --solver implicit-euler:max_iterations=1 --dt 0.01 --t-end 1 --out " + path);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("Newton"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stopped at t=0.01"), std::string::npos) << r.err;
  const CsvTable t = read_csv(path);
  ASSERT_EQ(t.rows.size(), 1u);  // the initial state, the last finite one
  EXPECT_EQ(t.rows[0][0], "0");
}

TEST(Failures, NoNonFiniteValueIsEverWrittenAsData) {
  EXPECT_EQ(csv_number(std::nan("")), missing_value);
  EXPECT_EQ(csv_number(INFINITY), missing_value);
  EXPECT_EQ(csv_number(-INFINITY), missing_value);
  EXPECT_EQ(csv_number(0.5), "0.5");
}

TEST(Temporaries, NamesCarryThePidInfix) {
  const std::string t = temporary_name("/a/b.csv");
  EXPECT_EQ(t, "/a/b.csv.tmp." + std::to_string(::getpid()));
  EXPECT_TRUE(is_temporary_name(t));
  EXPECT_FALSE(is_temporary_name("/a/b.csv"));
  EXPECT_FALSE(is_temporary_name("/a/b.tmp.csv"));
  EXPECT_FALSE(is_temporary_name("/a/b.csv.tmp."));
}

}  // namespace
}  // namespace solverlab
