// `solverlab list`: every problem and every solver, one per line, so scripts can
// read it (columns separated by two or more spaces).
#include <iomanip>
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "problems/registry.h"
#include "solvers/registry.h"

namespace solverlab {

void define_list(CLI::App& c) {
  add_examples(c, {"solverlab list", "solverlab list | grep symplectic"});
}

int command_list(const Arguments&) {
  std::cout << "problems:\n";
  for (const auto& p : problem_registry())
    std::cout << "  " << std::left << std::setw(22) << p.name << "  " << p.summary << "\n";
  std::cout << "solvers (name, family, order, f-evaluations per step, options, declared properties):\n";
  for (const auto& e : solver_registry()) {
    const Parameters defaults = e.options();
    auto solver = make_solver(e.name);
    const auto evals = solver->f_evals_per_step();
    std::string options;
    for (const auto& o : defaults.all())
      options += (options.empty() ? "" : ",") + o.name + "=" + o.text();
    std::cout << "  " << std::left << std::setw(22) << e.name << "  " << std::setw(12) << e.family
              << "  order=" << solver->order()
              << "  f/step="
              << (solver->is_adaptive()                   ? std::string("adaptive")
                  : e.properties.iterates_to_convergence ? std::string("newton")
                  : evals                                ? std::to_string(*evals)
                                                         : std::string("undeclared"))
              << (e.properties.needs_mechanical ? "  mechanical-only" : "")
              << (e.properties.needs_position_only_forces ? "  position-only-forces" : "")
              << (options.empty() ? "" : "  options:" + options) << "  [" << property_words(e.properties)
              << "]  " << e.summary << "\n";
  }
  return 0;
}

}  // namespace solverlab
