// Running the solverlab binary from a test as a user does: from a working folder, with
// relative paths. Each test process starts in a new empty folder of its own under the test
// temp dir (removed when the process ends), so a path such as "out/x" in a test means what
// it means to a user typing it, and any path interpreted twice shows up as a failure.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace solverlab::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The process's working folder, entered before any test runs (see above).
inline const std::string& work_dir() {
  // Never freed: the exit handler that removes the folder runs after static destructors
  // (it is registered before this variable's destructor would be), so it must not read a
  // destroyed string (ASan caught that once).
  static const std::string* const dir = [] {
    auto* d = new std::string(::testing::TempDir() + "solverlab_work_" + std::to_string(::getpid()));
    std::filesystem::remove_all(*d);
    std::filesystem::create_directories(*d);
    if (::chdir(d->c_str()) != 0) std::abort();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(*dir, ec);
    });
    return d;
  }();
  return *dir;
}
inline const bool entered_work_dir = !work_dir().empty();

// `arguments` is passed to the shell as written (quote where needed); the binary runs in
// `cwd` ("" for the process's working folder).
inline CliResult run_cli_in(const std::string& cwd, const std::string& arguments) {
  static int counter = 0;
  const std::string base = work_dir() + "/cli_" + std::to_string(counter++);
  const std::string command = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + std::string(SOLVERLAB_BINARY) +
                              " " + arguments + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

inline CliResult run_cli(const std::string& arguments) { return run_cli_in("", arguments); }

// `arguments` (no double quotes) run on a pseudo-terminal, as from a user's shell
// (util-linux `script`): `out` is what the terminal received, stdout and stderr together
// (script's own log, with its header and footer lines, goes to /dev/null).
inline CliResult run_cli_on_terminal(const std::string& arguments) {
  static int counter = 0;
  const std::string log = work_dir() + "/pty_" + std::to_string(counter++) + ".log";
  const std::string command = "script -qfec \"" + std::string(SOLVERLAB_BINARY) + " " + arguments +
                              "\" /dev/null </dev/null >" + log + " 2>&1";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(log);
  std::remove(log.c_str());
  return r;
}

// The contract for bad input: exit code 2, one line on stderr that names `part`, and
// nothing on stdout (no work started).
inline void expect_usage_error(const CliResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "work started before the error: " << r.out.substr(0, 200);
}

}  // namespace solverlab::testing
