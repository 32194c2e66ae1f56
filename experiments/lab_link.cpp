#include "experiments/lab_link.h"

#include <algorithm>

namespace solverlab {

LabLink lab_link(const std::string& problem, const std::vector<std::string>& settings,
                 const std::vector<std::string>& solvers, double dt, double t_end) {
  LabLink link{.scene = problem, .dt = dt, .t_end = t_end};
  for (const auto& s : settings) {
    const size_t eq = s.find('=');
    const std::string name = s.substr(0, eq), value = eq == std::string::npos ? "" : s.substr(eq + 1);
    // A later setting overrides an earlier one, as make_problem reads them.
    auto same = std::find_if(link.parameters.begin(), link.parameters.end(), [&](const auto& p) { return p.first == name; });
    if (same != link.parameters.end()) same->second = value;
    else link.parameters.emplace_back(name, value);
  }
  for (const auto& s : solvers)
    if (std::find(link.solvers.begin(), link.solvers.end(), s) == link.solvers.end()) link.solvers.push_back(s);
  return link;
}

}  // namespace solverlab
