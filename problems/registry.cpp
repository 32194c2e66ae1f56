#include "problems/registry.h"
#include "support/names.h"

#include <stdexcept>

namespace solverlab {

#define SOLVERLAB_PROBLEM(function) ProblemEntry function();
#include "problems/problem_list.inc"
#undef SOLVERLAB_PROBLEM

namespace {
std::deque<ProblemEntry>& entries() {
  static std::deque<ProblemEntry> all = {
#define SOLVERLAB_PROBLEM(function) function(),
#include "problems/problem_list.inc"
#undef SOLVERLAB_PROBLEM
  };
  return all;
}
}  // namespace

const std::deque<ProblemEntry>& problem_registry() { return entries(); }

const ProblemEntry& register_problem(ProblemEntry entry) {
  const std::string refused = "register_problem: cannot register problem '" + entry.name + "': ";
  if (entry.name.empty()) throw std::invalid_argument("register_problem: a problem needs a name");
  for (const auto& e : entries())
    if (e.name == entry.name) throw std::invalid_argument(refused + "the name is taken (" + e.summary + ")");
  if (!entry.make || !entry.parameters) throw std::invalid_argument(refused + "it needs parameters and make functions");
  return entries().emplace_back(std::move(entry));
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
