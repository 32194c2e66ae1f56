// The report's summary: per problem, per solver, the observed order, the max energy
// error at a common dt, the largest stable dt and the f-evaluations to reach 1e-6,
// gathered from the experiments' tables (whichever of them ran).
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace solverlab {

std::vector<ReportTable> summary_tables(const Tables& tables);

// Cells as the summary (and the solver cards) show them: a number to three significant
// digits, an order as format_order writes it; "n/a" for a run without the number.
std::string report_number(const std::string& cell);
std::string report_order(const std::string& cell);
// A stability table's row as its limit: "no interval", "numerical failure", ">= x" (stable
// up to the end of the search) or the largest stable omega dt.
std::string stability_limit_text(const CsvRecord& row);

}  // namespace solverlab
