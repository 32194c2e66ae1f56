// Fuzzes everything that parses user text on the command line: Arguments (options and
// numbers), Parameters::set_all (a problem's --set k=v, through make_problem) and
// make_solver's "name:k=v,..." specs. Input: lines; each line is one argument, one
// assignment and one solver spec. Bad input must be a UsageError; any other exception,
// crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/arguments.h"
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
  try {
    Arguments a(lines, "fuzz", {"dt", "t-end", "set", "every", "solver"}, {"quick", "force"});
    for (const char* name : {"dt", "t-end"}) a.optional_number(name);
    a.integer("every", 1, 1);
    a.all("set");
    a.positional(0, "PROBLEM");
    a.expect_positionals(3);
  } catch (const UsageError&) {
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
