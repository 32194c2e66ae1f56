// The report's first screen: "what this run shows". A few headline figures, chosen by name
// among those the suite drew, each with one sentence computed from the tables behind it
// (never written by hand about the figure), and a glossary of the terms the tables use.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace solverlab {

struct Headline {
  std::string experiment;            // its section (page) in the report
  std::vector<std::string> figures;  // shown side by side, those drawn
  std::string title;
  std::string sentence;  // generated from the tables; a power as TeX ($t^{2.0}$, reports/math_text.h)
};

// Each headline computes its sentence from the tables it names, or gives nullopt when they
// are absent (a --only or plan run) or hold too little to say it.
std::optional<Headline> energy_headline(const Tables& tables);        // Euler gains, Verlet bounded
std::optional<Headline> convergence_headline(const Tables& tables);   // the orders, one plot
std::optional<Headline> phase_headline(const Tables& tables);         // phase-error growth
std::optional<Headline> stability_headline(const Tables& tables);     // real-axis extents
std::optional<Headline> work_precision_headline(const Tables& tables);  // cheapest to an error
std::optional<Headline> stiffness_headline(const Tables& tables);     // the crossover
std::optional<Headline> errata_headline(const Tables& tables);        // the notes' claims

// Every headline whose tables are there, in reading order.
std::vector<Headline> key_findings(const Tables& tables);

// The least-squares slope of log y against log x (points with x, y > 0); nullopt for fewer
// than two such points (two at one x: slope 0, as LineFit says).
std::optional<double> log_log_slope(const std::vector<std::pair<double, double>>& points);

// "How to read this": every term the tables use, and what it means.
std::vector<std::pair<std::string, std::string>> glossary();

}  // namespace solverlab
