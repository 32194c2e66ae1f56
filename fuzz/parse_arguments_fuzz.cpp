// Fuzzes everything that parses user text on the command line: the CLI11 command line
// (cli/command_line.h: every subcommand's options, then Arguments' numbers), Parameters::set_all (a problem's --set k=v, through make_problem) and
// make_solver's "name:k=v,..." specs. Input: lines; each line is one argument, one
// assignment and one solver spec. Bad input must be a UsageError; any other exception,
// crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/arguments.h"
#include "cli/command_line.h"
#include "support/parameters.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"

using namespace solverlab;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // long inputs find nothing new and build large problems
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> lines;
  for (size_t start = 0; start <= text.size();) {
    const auto end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  // The lines as a command line (the first is the command), parsed but never run; then
  // every option read as a number, as the commands do.
  try {
    auto app = make_command_line();
    const auto invocation = parse_command_line(*app, lines);
    if (invocation.command) {
      const Arguments a(*invocation.app);
      for (const char* name : {"dt", "t-end", "max-steps", "every", "repeat", "jobs"})
        if (invocation.app->get_option_no_throw(std::string("--") + name)) a.integer(name, 1, 1);
    }
  } catch (const UsageError&) {
  } catch (const CLI::ParseError&) {  // --help, --version
  }
  const auto& problems = problem_registry();
  const auto& problem = problems[size == 0 ? 0 : data[0] % problems.size()];
  try {
    std::vector<std::string> assignments(lines.begin() + 1, lines.end());
    if (assignments.size() <= 8) make_problem(problem.name, assignments);
  } catch (const UsageError&) {
  }
  for (const auto& line : lines) {
    try {
      make_solver(line);
    } catch (const UsageError&) {
    }
  }
  return 0;
}
