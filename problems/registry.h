// The problems solverlab knows, by name. A new problem is one file in problems/ and one
// line in problems/problem_list.inc; how the suite runs it is declared above this layer
// (experiments/scene_uses.h). A program that links the library can also add one at run
// time: register_problem.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "problems/problem.h"
#include "support/errors.h"

namespace solverlab {

// The compiled-in problems in problem_list.inc's order, then those added by register_problem
// (a deque: an entry's address never changes).
const std::deque<ProblemEntry>& problem_registry();
// Adds a problem after the compiled-in ones; returns the stored entry. Throws
// std::invalid_argument naming the problem when the name is empty or taken, or `make` or
// `parameters` is empty. Register before running anything: registration is not
// synchronised with lookups made from other threads (the suite's workers).
const ProblemEntry& register_problem(ProblemEntry entry);
// Throws UsageError naming the valid problems.
const ProblemEntry& find_problem(const std::string& name);
// Builds a problem with the given "k=v" settings applied over its defaults.
std::unique_ptr<Problem> make_problem(const std::string& name,
                                      const std::vector<std::string>& settings = {});

}  // namespace solverlab
