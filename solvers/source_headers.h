// Each compiled-in solver's own description: the opening comment of its source file (its
// name, update formula, order, f-evaluations per step, source and properties), as data.
// The text is generated at build time from the solver files themselves
// (cmake/solver_headers.cmake), never copied by hand, so it is what the file says; the
// report's solver cards (reports/solver_cards.h) show it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace solverlab {

struct SourceHeader {
  std::string file;     // relative to the source root: "solvers/rk4.cpp"
  std::string text;     // the comment, "// " removed from each line, lines ending in '\n'
  // The update formula: the indented lines right after the first (title) line; empty when
  // the header writes none there (a library file describing several solvers in prose).
  std::string formula;
  // The header without its first line and formula: order, cost, source, properties.
  std::string notes;
  std::string title;    // the first line after "name — " (or "names -- ")
};

// The header of the file whose first line names this solver ("rk4 — ..." or
// "gsl-rk4, gsl-rk2imp -- ..."); nullopt for a solver registered at run time or one whose
// file's first line does not name it.
std::optional<SourceHeader> solver_source_header(const std::string& solver);

// The solver names a header's first line gives: "rk4 — title" or "a, b, c -- title".
std::vector<std::string> header_solver_names(const std::string& text);

// Splits a header's text into title, formula and notes (as above).
SourceHeader split_source_header(const std::string& file, const std::string& text);

}  // namespace solverlab
