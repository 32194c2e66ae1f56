// The solvers solverlab knows, by name. Adding one is a new file in solvers/ that
// defines `SolverEntry my_method_solver()` and one line in solvers/solver_list.inc.
// From then on it is in `solverlab list`, in every experiment and in every test.
// A program that links the library can also add its own at run time: register_solver.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "solvers/solver.h"
#include "support/errors.h"

namespace solverlab {

// The compiled-in solvers in solver_list.inc's order, then those added by register_solver
// in the order they were added. (A deque: registering one leaves references to the other
// entries valid.)
const std::deque<SolverEntry>& solver_registry();
const SolverEntry& find_solver(const std::string& name);  // throws UsageError

// Adds a solver at run time, for a program that links the library (examples/consumer/):
// from then on make_solver, find_solver, solver_registry() and everything that lists
// solvers -- the experiments, the registry-parameterised tests -- see it exactly as they
// see a compiled-in one. Returns the stored entry. Throws std::invalid_argument, naming
// the problem, when the name is empty, holds white space or a character of the spec
// syntax (':', ',', '='), or is already registered, or when `make` is empty or
// `properties.order` is not declared. An empty
// `options` means no options; an empty `family` becomes "registered".
// Register before running anything: registration is not synchronised with lookups made
// from other threads (the suite's workers).
const SolverEntry& register_solver(SolverEntry entry);
// The declared properties as words, for `solverlab list` and captions: "implicit
// one-step symplectic time-reversible A-stable R(z)" (R(z): a closed-form stability
// function; "2-step" for a multistep method).
std::string property_words(const SolverProperties& p);
// Parses "name" or "name:key=value,key=value" and builds the solver.
std::unique_ptr<Solver> make_solver(const std::string& spec);
// Throws UsageError when the solver cannot run on the problem (Verlet on a
// non-mechanical problem), naming the problem and why.
void check_fits(const Solver& solver, const Problem& problem);

}  // namespace solverlab
