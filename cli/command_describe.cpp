// `solverlab describe PROBLEM`: what a problem is, every parameter with its default,
// range and unit, its state layout and its invariants.
#include <iomanip>
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "support/format.h"
#include "problems/registry.h"

namespace solverlab {

void define_describe(CLI::App& c) {
  add_problem(c);
  add_settings(c);
  add_examples(c, {"solverlab describe kepler", "solverlab describe kepler --set eccentricity=0.9",
                   "solverlab describe rope-chain --set masses=50"});
}

int command_describe(const Arguments& a) {
  const std::string name = a.required("PROBLEM");
  const ProblemEntry& entry = find_problem(name);
  auto problem = make_problem(name, a.all("set"));
  const Parameters defaults = entry.parameters();

  std::cout << problem->name() << ": " << entry.summary << "\n\n";
  if (!problem->notes().empty()) std::cout << problem->notes() << "\n\n";
  // A scene without parameters (a published problem) says so instead of an empty heading.
  std::cout << (defaults.all().empty() ? "parameters: none (a fixed, published problem)\n" : "parameters (--set name=value):\n");
  for (size_t i = 0; i < defaults.all().size(); ++i) {
    const Parameter& d = defaults.all()[i];
    const Parameter& p = problem->parameters().all()[i];
    std::cout << "  " << std::left << std::setw(16) << d.name << " = " << std::setw(10) << p.text()
              << " default " << std::setw(8) << d.text() << " valid " << std::setw(18) << d.range()
              << " " << (d.unit.empty() ? "" : "[" + d.unit + "] ") << d.help << "\n";
  }
  const auto names = problem->component_names();
  std::cout << "\nstate (" << problem->dim() << " components):";
  const size_t shown = std::min<size_t>(names.size(), 12);
  for (size_t i = 0; i < shown; ++i) std::cout << " " << names[i];
  if (shown < names.size()) std::cout << " ... " << names.back();
  std::cout << "\n";
  if (problem->position_count() > 0)
    std::cout << "mechanical: s = [q; v], " << problem->position_count()
              << " positions (Verlet-type solvers apply)"
              << "; forces " << force_type_name(force_type(*problem))
              << "\n";
  if (const auto period = problem->period())
    std::cout << "period: " << format_significant(period->value, 4) << " = " << period->formula
              << " (--periods N runs N of them)\n";
  else
    std::cout << "period: none with these parameters (give --t-end T)\n";
  std::cout << "invariants: " << (problem->has_energy() ? "energy" : "(none)");
  for (const auto& inv : problem->invariant_names()) std::cout << ", " << inv;
  std::cout << "\nexact solution: " << (problem->has_exact() ? "yes" : "no")
            << "\njacobian: "
            << (problem->has_jacobian() ? (problem->jacobian_is_sparse() ? "analytic, sparse"
                                                                         : "analytic")
                                        : "finite differences")
            << "\nconstraints: " << (problem->has_constraints() ? "yes" : "none") << "\n";
  return 0;
}

}  // namespace solverlab
