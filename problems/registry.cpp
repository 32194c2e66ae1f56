#include "problems/registry.h"
#include "support/names.h"

namespace solverlab {

#define SOLVERLAB_PROBLEM(function) ProblemEntry function();
#include "problems/problem_list.inc"
#undef SOLVERLAB_PROBLEM

const std::vector<ProblemEntry>& problem_registry() {
  static const std::vector<ProblemEntry> entries = {
#define SOLVERLAB_PROBLEM(function) function(),
#include "problems/problem_list.inc"
#undef SOLVERLAB_PROBLEM
  };
  return entries;
}

const ProblemEntry& find_problem(const std::string& name) {
  return find_by_name(problem_registry(), name, "problem");
}

std::unique_ptr<Problem> make_problem(const std::string& name,
                                      const std::vector<std::string>& settings) {
  const ProblemEntry& entry = find_problem(name);
  Parameters p = entry.parameters();
  p.set_all(settings, name);
  return entry.make(p);
}

}  // namespace solverlab
