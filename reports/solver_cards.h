// One card per registered solver: DIR/solvers/NAME.html and a section of
// report.md. Every fact comes from data: the formula, order and cost from the solver's own
// source header (solvers/source_headers.h, generated from the file at build time) and its
// registry entry; the observed orders, energy classes and stability limits per scene from
// the suite's tables; the measured stability extents from its stability-regions grid, beside
// the extents of its declared R(z); the figures from the report's figure list.
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "solvers/solver.h"

namespace solverlab {

// A figure of the report, as the cards link to it.
struct CardFigure {
  std::string experiment;  // the folder it is drawn in
  Figure figure;
  bool drawn = false;
};

// One scene's line on a card: "-" where the experiment did not run the scene, "not run"
// where it ran the scene without this solver.
struct CardScene {
  std::string scene;
  std::string observed_order = "-";  // convergence-*: fitted_order ("(!)": flagged)
  std::string energy_class = "-";    // energy-*, the row with last = 1
  std::string stability_limit = "-"; // stability-*: largest stable omega dt (theory beside it)
  // guide-*: per target, its cheapest search's answer (f-evaluations and median wall time),
  // "missed" (with the closest error) or "pruned": adaptive solvers' measured cost too.
  std::string cheapest = "-";
};

// Where |R| <= 1 reaches from z = 0 along the negative real and the positive imaginary
// axis: measured on the stability-regions grid, and from the declared R(z).
struct CardExtents {
  bool measured = false;        // the solver has a stability-regions grid in the tables
  std::string real = "-", imaginary = "-";                // measured, "-" without a grid
  std::string theory_real = "-", theory_imaginary = "-";  // "-" without a declared R(z)
};

struct SolverCard {
  std::string name, summary, family, properties;
  std::string order, cost;     // Solver::order(), f_evals_per_step() at the default options
  std::string source_file, title, formula, notes;  // from the source header; empty: none
  std::vector<CardScene> scenes;
  // Generated from its measured facts: the guide rows it wins or ties, its bounded energy; its
  // drifting energy, missing stability interval or limit, and targets it failed to reach.
  std::vector<std::string> use_for, avoid_for;
  CardExtents extents;
  std::vector<CardFigure> figures;   // every figure it appears in
  std::vector<CardFigure> regions;   // its stability-region figure(s)
};

// Whether a figure shows the solver. A described figure (panels or frames): a panel is
// titled by the solver, a curve has its look (solver_look) or draws the rows whose "solver"
// column names it; or the figure reads the solver's own table (below). TRANSITIONAL, a figure
// still on a gnuplot script: the rule: its gnuplot script names the solver as the
// start of a quoted string ('S', 'S:key=value', 'S (p = 4.02)', "S\n..."), which is how
// every figure selects a solver's rows (gnuplot_column_is: strcol(n) eq 'S') and titles its
// curve or panel; or it reads the solver's own table, one without a "solver" column whose
// name ends in "-S", S the longest registered name that does (the stability-regions grids).
// A table's rows alone do not decide: a figure often plots a few of the solvers its table
// holds (the hand-written ones of a convergence table, the panels' curves of the shared
// stability-regions-boundary table).
bool figure_shows_solver(const Figure& figure, const std::string& solver, const Tables& tables);

SolverCard solver_card(const SolverEntry& entry, const Tables& tables,
                       const std::vector<CardFigure>& figures);

// A card outside a report (`solverlab check --out DIR`, reports/check_card.h): its page,
// its markdown in one folder, its figures in folders below it (CardFigure::experiment), no
// report to link back to, and sections of its own after the card's.
struct StandaloneCard {
  std::string html_sections, markdown_sections;
};

// The card as a page of its own (links relative to DIR/solvers/) and as a markdown
// subsection of report.md (links relative to DIR); with `standalone`, both relative to
// the folder they are in.
// `nav`: the report's navigation bar for the page (reports/pages.h), "" for a link back.
std::string card_html(const SolverCard& card, const std::string& style, const StandaloneCard* standalone = nullptr,
                      const std::string& nav = "");
std::string card_markdown(const SolverCard& card, const StandaloneCard* standalone = nullptr);

// Writes DIR/solvers/NAME.html for every registered solver (atomically, support/output_file.h)
// and appends to `index_html` the list of links to them and to `report_md` the "Solver
// cards" section.
void write_solver_cards(const std::string& out, const Tables& tables,
                        const std::vector<CardFigure>& figures, const std::string& style,
                        std::ostream& index_html, std::ostream& report_md, const std::string& nav = "");

}  // namespace solverlab
