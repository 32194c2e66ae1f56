// Faults: a suite killed mid-run (SIGINT, as Ctrl-C sends to the terminal's process group,
// and SIGKILL) leaves no truncated file under a real name; after SIGINT it leaves no
// temporaries either and exits 130; rerun with --force it produces the complete result,
// equal to an uninterrupted run. If the suite finished before the signal, the same checks
// hold (a complete result passes them).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "support/csv.h"
#include "support/interrupt.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

// Starts the suite in its own process group, signals the group after `delay`, and returns
// the wait status.
int run_and_signal(const std::string& out, int signal, std::chrono::milliseconds delay) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(SOLVERLAB_BINARY, SOLVERLAB_BINARY, "suite", "--quick", "--only", "convergence", "--jobs", "2",
            "--force", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: the child may not have run yet
  std::this_thread::sleep_for(delay);
  ::kill(-pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Every file under a real name is complete: CSVs parse (a truncated one has no final
// newline), PNGs have their signature, SVGs and index.html are closed.
void expect_only_complete_files(const std::string& dir, bool temporaries_allowed) {
  for (const auto& f : testing::files_under(dir)) {
    const std::string path = dir + "/" + f;
    if (is_temporary_name(f)) {
      EXPECT_TRUE(temporaries_allowed) << "temporary left behind: " << f;
      continue;
    }
    const std::string ext = fs::path(f).extension().string();
    if (ext == ".csv") {
      EXPECT_NO_THROW(read_csv(path)) << f;
    } else if (ext == ".png") {
      EXPECT_TRUE(testing::is_png(path)) << f;
    } else if (ext == ".svg") {
      EXPECT_EQ(testing::xml_problem(testing::read_file(path)), "") << f;
    } else if (ext == ".html") {
      EXPECT_NE(testing::read_file(path).find("</html>"), std::string::npos) << f;
    }
  }
}

void interrupt_then_rerun(int signal) {
  const auto& reference = testing::convergence_reference();
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const std::string out = testing::fresh_dir(std::string("killed_") + strsignal(signal));
  const int status = run_and_signal(out, signal, std::chrono::milliseconds(1000));
  const bool finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (signal == SIGINT && !finished) {
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << "status " << status;
  }
  if (signal == SIGKILL && !finished) {
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  }
  ::testing::Test::RecordProperty("finished_before_signal", finished ? "yes" : "no");
  expect_only_complete_files(out, signal == SIGKILL);

  const auto rerun = testing::run_cli("suite --quick --only convergence --jobs 2 --force --out " + out);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  expect_only_complete_files(out, false);  // --force removed what SIGKILL left
  EXPECT_EQ(testing::data_tables(out), testing::data_tables(reference.dir));
  EXPECT_EQ(testing::files_under(out).size(), testing::files_under(reference.dir).size());
}

TEST(SuiteInterrupt, SigintLeavesOnlyCompleteFilesAndNoTemporaries) { interrupt_then_rerun(SIGINT); }

TEST(SuiteInterrupt, SigkillLeavesNoTruncatedFileUnderARealName) { interrupt_then_rerun(SIGKILL); }

}  // namespace
}  // namespace solverlab
