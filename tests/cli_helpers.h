// Running the solverlab binary from a test: exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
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

// `arguments` is passed to the shell as written (quote where needed).
inline CliResult run_cli(const std::string& arguments) {
  static int counter = 0;
  const std::string base = ::testing::TempDir() + "solverlab_cli_" + std::to_string(::getpid()) +
                           "_" + std::to_string(counter++);
  const std::string command = std::string(SOLVERLAB_BINARY) + " " + arguments + " >" + base +
                              ".out 2>" + base + ".err";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace solverlab::testing
