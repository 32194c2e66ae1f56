// The problems solverlab knows, by name. A new problem is one file in problems/ and one
// line in problems/problem_list.inc.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "problems/problem.h"
#include "support/errors.h"

namespace solverlab {

const std::vector<ProblemEntry>& problem_registry();
// Throws UsageError naming the valid problems.
const ProblemEntry& find_problem(const std::string& name);
// Builds a problem with the given "k=v" settings applied over its defaults.
std::unique_ptr<Problem> make_problem(const std::string& name,
                                      const std::vector<std::string>& settings = {});

}  // namespace solverlab
