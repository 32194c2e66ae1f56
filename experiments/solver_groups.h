// Solvers split into panels that each stay readable: one panel per family (hand-written,
// odeint, gsl, sundials), a family of more than `most` (max_curves_per_panel) split into its explicit
// and its implicit solvers, and a part still larger into equal chunks, in the order given.
// A figure of one curve per solver draws one panel per group, on shared axes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace solverlab {

inline constexpr size_t max_curves_per_panel = 8;

struct SolverGroup {
  std::string title;  // "gsl", "hand-written, explicit", "hand-written, explicit (2 of 2)"
  std::vector<std::string> solvers;
};

// The groups of `solvers` (specs, "rk4" or "backwind-euler:iterations=2"), families in
// first-seen order, each solver's family and implicitness from its registry entry; `most`
// solvers a group at the most (fewer leave room for a panel's guide curves).
std::vector<SolverGroup> family_groups(const std::vector<std::string>& solvers, size_t most = max_curves_per_panel);

}  // namespace solverlab
