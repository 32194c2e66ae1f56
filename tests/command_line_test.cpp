// The command line as a user meets it (cli/command_line.h): every command's --help lists
// every option it defines and examples that parse and run; --version names the build and
// the libraries; a typo gets a "did you mean" and a far-off name does not; a repeated
// single-valued option and a switch given a value are refused.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <gsl/gsl_version.h>
#include <sundials/sundials_config.h>

#include <algorithm>
#include <sstream>

#include "cli/command_line.h"
#include "support/build_info.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

using testing::run_cli;

const CLI::App& command_app(const CLI::App& app, const std::string& name) {
  return *app.get_subcommand(name);
}

// The lines after "Examples:" in a command's footer, each without "solverlab " and without
// a trailing "# comment" or "| pipe".
std::vector<std::string> examples_of(const CLI::App& command) {
  std::istringstream in(command.get_footer());
  std::vector<std::string> examples;
  bool in_examples = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Examples:") in_examples = true;
    else if (in_examples) {
      line = line.substr(line.find("solverlab ") + 10);
      line = line.substr(0, std::min(line.find(" #"), line.find(" |")));
      examples.push_back(line.substr(0, line.find_last_not_of(' ') + 1));
    }
  }
  return examples;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

std::vector<std::string> command_names() {
  std::vector<std::string> names;
  for (const auto& c : commands()) names.push_back(c.name);
  return names;
}

class EveryCommand : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryCommand, HelpListsEveryOptionAndExamples) {
  const auto app = make_command_line();
  const CLI::App& command = command_app(*app, GetParam());
  const auto r = run_cli(GetParam() + " --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("Usage: solverlab " + GetParam()), std::string::npos) << r.out;
  for (const CLI::Option* o : command.get_options()) {
    const std::string name = o->get_lnames().empty() ? o->get_name() : "--" + o->get_lnames().front();
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " missing from\n" << r.out;
  }
  const auto examples = examples_of(command);
  EXPECT_GE(examples.size(), 2u) << r.out;
  for (const auto& e : examples) EXPECT_NE(r.out.find("solverlab " + e), std::string::npos) << e;
}

TEST_P(EveryCommand, HelpCommandPrintsTheSameHelp) {
  EXPECT_EQ(run_cli("help " + GetParam()).out, run_cli(GetParam() + " --help").out);
  EXPECT_EQ(run_cli(GetParam() + " -h").out, run_cli(GetParam() + " --help").out);
}

TEST_P(EveryCommand, ExamplesParseAsThisCommand) {
  for (const auto& example : examples_of(command_app(*make_command_line(), GetParam()))) {
    auto app = make_command_line();
    const auto invocation = parse_command_line(*app, words(example));
    ASSERT_NE(invocation.command, nullptr) << example;
    EXPECT_EQ(invocation.command->name, GetParam()) << example;
  }
}

// The examples a user can try in a second: every one exits 0, or 3 where it shows a method
// blowing up (animate's rope with euler: the documented numerical-failure code, its panel
// named on stderr). (suite, claims and report run for minutes or need a suite's output; their
// runs are tested in suite_test and claims tests.)
TEST_P(EveryCommand, QuickExamplesRun) {
  // lab runs every claim too (its page shows them); the lab's browser tests run it.
  if (GetParam() == "suite" || GetParam() == "claims" || GetParam() == "report" || GetParam() == "lab") GTEST_SKIP();
  for (const auto& example : examples_of(command_app(*make_command_line(), GetParam()))) {
    const auto r = run_cli(example);
    const bool shows_a_blow_up = r.exit_code == 3 && r.err.find(" stopped at t = ") != std::string::npos;
    EXPECT_TRUE(r.exit_code == 0 || shows_a_blow_up) << "solverlab " << example << "\n" << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Commands, EveryCommand, ::testing::ValuesIn(command_names()),
                         [](const auto& info) { return info.param; });

TEST(CommandLine, VersionNamesTheBuildAndEveryLibrary) {
  const auto r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string eigen = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                            "." + std::to_string(EIGEN_MINOR_VERSION);
  for (const std::string& part : {"solverlab " + solverlab_version() + " (commit ", std::string(BOOST_LIB_VERSION),
                                 eigen, std::string(GSL_VERSION), std::string(SUNDIALS_VERSION),
                                 std::string(CLI11_VERSION)})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " missing from\n" << r.out;
}

TEST(CommandLine, NoCommandIsUsageOnStderrAndExit2) {
  const auto r = run_cli("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("Usage: solverlab"), std::string::npos) << r.err;
  for (const auto& name : command_names()) EXPECT_NE(r.err.find(name), std::string::npos) << name;
}

TEST(CommandLine, RepeatableOptionsAddUp) {
  const auto r = run_cli("run harmonic --solver rk4 --dt 0.5 --t-end 1 --set omega=2 --set x0=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n0,0.5,0,"), std::string::npos) << r.out;  // x0 = 0.5, v0 = 0 at t = 0
}

struct BadInput {
  const char* arguments;
  const char* message_part;  // in the one line on stderr
  bool suggests;             // whether it says "did you mean"
};

class Mistyped : public ::testing::TestWithParam<BadInput> {};

TEST_P(Mistyped, IsOneLineExit2WithASuggestionOnlyWhenClose) {
  const auto r = run_cli(GetParam().arguments);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  EXPECT_NE(r.err.find(GetParam().message_part), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("did you mean") != std::string::npos, GetParam().suggests) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Names, Mistyped,
    ::testing::Values(
        BadInput{"run keplr --solver rk4 --dt 0.1 --t-end 1", "did you mean 'kepler'?", true},
        BadInput{"run zzzzzz --solver rk4 --dt 0.1 --t-end 1", "unknown problem 'zzzzzz'; valid: harmonic", false},
        BadInput{"run kepler --solver rk44 --dt 0.1 --t-end 1", "did you mean 'rk4'?", true},
        BadInput{"run kepler --solver zzzzzz --dt 0.1 --t-end 1", "unknown solver 'zzzzzz'; valid: euler", false},
        BadInput{"rnu kepler", "unknown command 'rnu'; did you mean 'run'?", true},
        BadInput{"zzzzzz", "unknown command 'zzzzzz'; valid: list", false},
        BadInput{"suite --only convergance --out x", "did you mean 'convergence'?", true},
        BadInput{"claims --only euler-add-energy", "did you mean 'euler-adds-energy'?", true},
        BadInput{"claims --only zzzzzz", "unknown claim 'zzzzzz'; valid: euler-adds-energy", false},
        BadInput{"run kepler --solvr rk4 --dt 0.1 --t-end 1", "unknown option --solvr; did you mean --solver?", true},
        BadInput{"run kepler --solver rk4 --dt 0.1 --t-end 1 --zzzzzz", "unknown option --zzzzzz; valid: --solver", false},
        BadInput{"score kepler --solver rk4 --dt 0.1 --t-end 1 --format jsn", "'jsn' is not valid; valid: json, csv", false}));

INSTANTIATE_TEST_SUITE_P(
    Shapes, Mistyped,
    ::testing::Values(
        BadInput{"run harmonic --solver rk4 --dt 0.1 --dt 0.2 --t-end 1", "--dt given 2 times ('0.1', '0.2')", false},
        BadInput{"run harmonic --solver rk4 --solver euler --dt 0.1 --t-end 1", "--solver given 2 times", false},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --force=false", "--force is a switch and takes no value", false},
        BadInput{"run harmonic extra --solver rk4 --dt 0.1 --t-end 1", "unexpected argument 'extra'", false},
        BadInput{"run --solver rk4 --dt 0.1 --t-end 1", "PROBLEM is required; valid: harmonic", false},
        BadInput{"run harmonic --solver rk4 --dt", "--dt", false},
        // Found by fuzz_parse_arguments: an option of dashes only once threw std::out_of_range.
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 --=t", "unknown option --; valid: --solver", false},
        BadInput{"run harmonic --solver rk4 --dt 0.1 --t-end 1 ---", "unknown option ---; valid: --solver", false}));

}  // namespace
}  // namespace solverlab
