// Output paths as users give them. Relative folders work for every command that
// writes; nothing that is not ours is ever replaced (a FIFO, a terminal device, the target
// of a symbolic link, a file behind /dev/stdout); a directory where a file belongs, or two
// outputs naming one file, is bad input before any work; every option an error message
// suggests is accepted by the command that printed it; a single-valued option given twice
// is refused. No test here writes to /dev/null: the device case uses a pseudo-terminal of
// the test's own (devpts allows no regular file, so even a buggy rename could not replace it).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/output_file.h"
#include "tests/suite_helpers.h"
#include "support/errors.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_cli;

const std::string small_run = "run harmonic --solver rk4 --dt 0.5 --t-end 1";
const std::string csv_header = "t,x,v,energy\n";

bool is_fifo(const std::string& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

TEST(OutputPaths, RelativeOutWritesTheFileWhereTheUserSaid) {
  fs::create_directories("out/rel");
  const auto r = run_cli(small_run + " --out out/rel/run.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file("out/rel/run.csv").substr(0, csv_header.size()), csv_header);
}

TEST(OutputPaths, DashIsStandardOutput) {
  const auto r = run_cli(small_run + " --out -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, csv_header.size()), csv_header);
  EXPECT_FALSE(fs::exists("-"));
}

TEST(OutputPaths, FifoIsWrittenThroughAndStaysAFifo) {
  fs::create_directories("out/fifo");
  ASSERT_EQ(::mkfifo("out/fifo/pipe", 0600), 0);
  // A reader in the background, as `solverlab run ... --out pipe` would have in a shell.
  const std::string command = "cat out/fifo/pipe > out/fifo/copy & " + std::string(SOLVERLAB_BINARY) +
                              " " + small_run + " --out out/fifo/pipe 2>out/fifo/err; code=$?; wait; exit $code";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file("out/fifo/err");
  EXPECT_TRUE(is_fifo("out/fifo/pipe")) << "the FIFO was replaced";
  EXPECT_EQ(read_file("out/fifo/copy").substr(0, csv_header.size()), csv_header);
  for (const auto& e : fs::directory_iterator("out/fifo"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(OutputPaths, TerminalDeviceIsWrittenThroughAndNeedsNoForce) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string device = ::ptsname(master);
  const auto r = run_cli(small_run + " --out " + device);  // no --force: it is not a file of ours
  EXPECT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << device << " is no longer a character device";
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  char buffer[4096];
  const ssize_t n = ::read(master, buffer, sizeof buffer);
  ASSERT_GT(n, 0);
  EXPECT_NE(std::string(buffer, size_t(n)).find("t,x,v,energy"), std::string::npos);
  ::close(master);
}

TEST(OutputPaths, OutputTargetClassifiesWithoutWriting) {
  EXPECT_EQ(output_target("-").kind, OutputTarget::Kind::standard_output);
  EXPECT_EQ(output_target("/dev/stdout").kind, OutputTarget::Kind::standard_output);
  EXPECT_EQ(output_target("/dev/null").kind, OutputTarget::Kind::in_place);
  EXPECT_EQ(output_target("/dev/stderr").kind, OutputTarget::Kind::in_place);
  fs::create_directories("out/classify");
  EXPECT_EQ(output_target("out/classify/new.csv").kind, OutputTarget::Kind::atomic);
  EXPECT_FALSE(output_target("out/classify/new.csv").exists);
  EXPECT_THROW(output_target("out/classify"), UsageError);
  EXPECT_THROW(output_target("out/no-such-folder/x.csv"), UsageError);
}

TEST(OutputPaths, SymbolicLinkIsFollowedAndStaysALink) {
  fs::create_directories("out/link/target");
  { std::ofstream("out/link/target/real.csv") << "old\n"; }
  fs::create_symlink("target/real.csv", "out/link/run.csv");
  const auto refused = run_cli(small_run + " --out out/link/run.csv");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(read_file("out/link/target/real.csv"), "old\n");
  const auto forced = run_cli(small_run + " --out out/link/run.csv --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_TRUE(fs::is_symlink("out/link/run.csv"));
  EXPECT_EQ(read_file("out/link/target/real.csv").substr(0, csv_header.size()), csv_header);
  // A dangling link: its target is created, the link kept.
  fs::create_symlink("target/later.csv", "out/link/dangling.csv");
  const auto created = run_cli(small_run + " --out out/link/dangling.csv");
  ASSERT_EQ(created.exit_code, 0) << created.err;
  EXPECT_TRUE(fs::is_symlink("out/link/dangling.csv"));
  EXPECT_EQ(read_file("out/link/target/later.csv").substr(0, csv_header.size()), csv_header);
}

TEST(OutputPaths, DevStdoutRedirectedToAFileIsWrittenThrough) {
  fs::create_directories("out/stdout");
  { std::ofstream("out/stdout/log") << "kept line\n"; }
  // `>>`: the shell appends; solverlab writes through its standard output, never renaming
  // a new file over the log (which would drop its first line).
  const std::string command = std::string(SOLVERLAB_BINARY) + " " + small_run +
                              " --out /dev/stdout >> out/stdout/log 2>out/stdout/err";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file("out/stdout/err");
  EXPECT_EQ(read_file("out/stdout/log").substr(0, 10 + csv_header.size()), "kept line\n" + csv_header);
  const std::string to_stderr = std::string(SOLVERLAB_BINARY) + " " + small_run +
                                " --out /dev/stderr 2>> out/stdout/log";
  EXPECT_EQ(std::system(to_stderr.c_str()), 0);
  EXPECT_EQ(read_file("out/stdout/log").substr(0, 10 + csv_header.size()), "kept line\n" + csv_header);
  EXPECT_FALSE(fs::is_symlink("out/stdout/log"));
}

TEST(OutputPaths, DirectoryAsOutIsBadInputBeforeAnyWork) {
  fs::create_directories("out/adir");
  // 10^7 steps would take seconds; refused at once, the folder untouched.
  const auto r = run_cli("run harmonic --solver rk4 --dt 1e-6 --t-end 10 --out out/adir");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory("out/adir"));
  EXPECT_TRUE(fs::is_empty("out/adir"));
}

TEST(OutputPaths, OutAndContactsNamingOneFileAreRefused) {
  fs::create_directories("out/same");
  const std::string ball = "run bouncing-ball --solver velocity-verlet --dt 0.01 --t-end 1";
  const auto r = run_cli(ball + " --out out/same/a.csv --contacts out/same/a.csv");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("same file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("out/same/a.csv"));
  { std::ofstream("out/same/b.csv") << "old\n"; }
  fs::create_symlink("b.csv", "out/same/alias.csv");
  const auto aliased = run_cli(ball + " --out out/same/b.csv --contacts out/same/alias.csv --force");
  EXPECT_EQ(aliased.exit_code, 2) << aliased.err;
  EXPECT_EQ(read_file("out/same/b.csv"), "old\n");
  const auto both_stdout = run_cli(ball + " --contacts -");
  EXPECT_EQ(both_stdout.exit_code, 2) << both_stdout.err;
  const auto apart = run_cli(ball + " --out out/same/t.csv --contacts out/same/c.csv");
  EXPECT_EQ(apart.exit_code, 0) << apart.err;
  EXPECT_EQ(read_file("out/same/c.csv").substr(0, 16), "t,kind,x,y,vx,vy");
}

TEST(OutputPaths, SuiteIntoADeviceIsRefusedAndTheDeviceSurvives) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string device = ::ptsname(master);
  const auto r = run_cli("suite --quick --only convergence --force --out " + device);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  ::close(master);
}

TEST(OutputPaths, ReportOverItsOwnReportNeedsForce) {
  const auto& reference = testing::convergence_reference();
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  fs::create_directories("out");
  fs::copy(reference.dir, "out/own", fs::copy_options::recursive);
  const std::string before = read_file("out/own/index.html");
  for (const std::string args : {"report --from out/own --out out/own", "report --from out/own"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  }
  EXPECT_EQ(read_file("out/own/index.html"), before);
  const auto forced = run_cli("report --from out/own --out out/own --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(testing::report_html("out/own").find("not drawn"), std::string::npos);
}

// A hint an error message gives, applied: each `--name=value` or `--name VALUE` it suggests
// (placeholders filled from `fill`) replaces that option in the command or is appended;
// "not --name" removes it.
std::string apply_hint(std::string command, const std::string& message) {
  const std::map<std::string, std::string> fill = {{"H", "0.25"}, {"TOL", "1e-6"}};
  static const std::regex removed(R"(not (--[a-z-]+))");
  for (std::sregex_iterator m(message.begin(), message.end(), removed), end; m != end; ++m)
    command = std::regex_replace(command, std::regex(" " + (*m)[1].str() + "[ =][^ ]+"), "");
  static const std::regex suggested(R"((?:pass|raise it with|give) (--[a-z-]+)(?:=([^ ;,)]+)| ([A-Z]+))?)");
  std::smatch m;
  if (!std::regex_search(message, m, suggested)) return "";
  const std::string name = m[1].str();
  std::string value = m[2].matched ? m[2].str() : m[3].matched ? fill.at(m[3].str()) : "";
  const std::string option = value.empty() ? " " + name : " " + name + "=" + value;
  const std::regex existing(" " + name + "(?:[ =][^ -][^ ]*)?(?= |$)");
  return std::regex_search(command, existing) ? std::regex_replace(command, existing, option) : command + option;
}

TEST(ErrorHints, EverySuggestedOptionIsAcceptedByTheCommandThatSuggestedIt) {
  fs::create_directories("out/hints");
  { std::ofstream("out/hints/exists.csv") << "old\n"; }
  const std::vector<std::string> commands = {
      "score kepler --solver rk4 --dt 0.03 --t-end 1",                           // --last-step=shorten
      "run kepler --solver rk4 --dt 0.03 --t-end 1",                             // --last-step=shorten
      "run harmonic --solver rk4 --dt 0.001 --t-end 1 --max-steps 100",          // --max-steps=1000
      "score harmonic --solver rk4 --dt 0.001 --t-end 1 --max-steps 100",        // --max-steps=1000
      "converge harmonic --solver rk4 --dts 0.001,0.01 --t-end 1 --max-steps 100",
      "score harmonic --solver rk4 --t-end 1",                                   // --dt H
      "score harmonic --solver rk4 --tol 1e-6 --t-end 1",                        // --dt, not --tol
      "run harmonic --solver rk4 --tol 1e-6 --t-end 1",                          // --dt
      "run harmonic --solver rk4 --t-end 1",                                     // --dt
      small_run + " --out out/hints/exists.csv",                                 // --force
      "run harmonic --solver rk4 --dt 1e-20 --t-end 1 --max-steps 100",          // --dt=0.01 (no --max-steps fits)
      "score harmonic --solver rk4 --dt 1e-320 --t-end 1 --max-steps 100",       // --dt=0.01
      "stability harmonic --solver rk4 --steps 1e12",                            // --steps=2000
      "score harmonic --solver rk4 --solver odeint-dopri5 --dt 0.1 --t-end 1",   // --tol TOL
      "converge harmonic --solver rk4 --dts 0.3,0.1 --t-end 1 --max-steps 5",    // --max-steps=10
  };
  for (const auto& command : commands) {
    const auto bad = run_cli(command);
    ASSERT_EQ(bad.exit_code, 2) << command << ": " << bad.err;
    const std::string fixed = apply_hint(command, bad.err);
    ASSERT_FALSE(fixed.empty()) << command << ": no suggestion found in: " << bad.err;
    const auto good = run_cli(fixed);
    EXPECT_EQ(good.exit_code, 0) << command << "\n  said: " << bad.err << "  ran: " << fixed
                                 << "\n  got: " << good.err;
  }
}

// A step that does not divide T: run and score take --last-step and their hint names it;
// animate does not take it, and its hint gives only the step that divides.
TEST(ErrorHints, OnlyACommandThatTakesLastStepIsToldOfIt) {
  fs::create_directories("out/hints");
  for (const std::string command : {"run harmonic --solver rk4 --dt 0.3 --t-end 1",
                                    "score harmonic --solver rk4 --dt 0.3 --t-end 1"}) {
    const auto r = run_cli(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("--last-step=shorten"), std::string::npos) << command << ": " << r.err;
  }
  for (const std::string command : {"animate harmonic --solver rk4 --dt 0.3 --t-end 1 --out out/hints/a.gif"}) {
    const auto r = run_cli(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("give --dt="), std::string::npos) << command << ": " << r.err;
    EXPECT_EQ(r.err.find("--last-step"), std::string::npos) << command << ": " << r.err;
  }
}

TEST(ErrorHints, TheHintApplierCanFail) {
  // The applier finds, replaces, removes and fills; a message without a hint gives nothing
  // (which fails the test above, so a hint phrased in a way it cannot read is noticed).
  EXPECT_EQ(apply_hint("run x --dt 1", "no suggestion here"), "");
  EXPECT_EQ(apply_hint("run x --max-steps 100", "raise it with --max-steps=1000"), "run x --max-steps=1000");
  EXPECT_EQ(apply_hint("score x --tol 1e-6", "give --dt H, not --tol"), "score x --dt=0.25");
}

TEST(SmallTruths, ASingleValuedOptionGivenTwiceIsRefusedByName) {
  for (const std::string& args : std::vector<std::string>{small_run + " --dt 0.25", "run harmonic --solver rk4 --solver euler --dt 0.5 --t-end 1",
                                  "converge harmonic --solver rk4 --dts 0.1 --t-end 1 --t-end 2",
                                  "suite --quick --only convergence --out out/a --out out/b"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("given 2 times"), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists("out/a") || fs::exists("out/b"));
  // Repeatable ones stay repeatable.
  EXPECT_EQ(run_cli("score harmonic --solver rk4 --solver euler --dt 0.5 --dt 0.25 --t-end 1").exit_code, 0);
}

TEST(SmallTruths, TEndZeroIsRefusedAsTheReadmeSays) {
  const auto r = run_cli("run harmonic --solver rk4 --dt 0.5 --t-end 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--t-end must be a positive"), std::string::npos) << r.err;
  EXPECT_NE(read_file(std::string(SOLVERLAB_SOURCE_DIR) + "/README.md").find("`--t-end T` | horizon, > 0"),
            std::string::npos)
      << "README's run table must say the horizon is > 0";
}

}  // namespace
}  // namespace solverlab
