#include "experiments/solver_groups.h"

#include <algorithm>

#include "solvers/registry.h"

namespace solverlab {

std::vector<SolverGroup> family_groups(const std::vector<std::string>& solvers, size_t most) {
  const auto entry = [](const std::string& spec) -> const SolverEntry& { return find_solver(spec.substr(0, spec.find(':'))); };
  std::vector<std::string> families;
  for (const auto& s : solvers)
    if (std::find(families.begin(), families.end(), entry(s).family) == families.end()) families.push_back(entry(s).family);
  std::vector<SolverGroup> out;
  const auto chunk = [&](const std::string& title, const std::vector<std::string>& part) {
    const size_t n = (part.size() + most - 1) / most;
    for (size_t i = 0, from = 0; i < n; ++i) {
      const size_t to = from + (part.size() - from + n - i - 1) / (n - i);  // equal chunks, the larger first
      out.push_back({n == 1 ? title : title + " (" + std::to_string(i + 1) + " of " + std::to_string(n) + ")",
                     {part.begin() + long(from), part.begin() + long(to)}});
      from = to;
    }
  };
  for (const auto& family : families) {
    std::vector<std::string> all, sides[2];
    for (const auto& s : solvers)
      if (entry(s).family == family) all.push_back(s), sides[entry(s).properties.implicit].push_back(s);
    if (all.size() <= most) {
      out.push_back({family, all});
      continue;
    }
    for (const bool implicit : {false, true})
      if (!sides[implicit].empty()) chunk(family + (implicit ? ", implicit" : ", explicit"), sides[implicit]);
  }
  return out;
}

}  // namespace solverlab
