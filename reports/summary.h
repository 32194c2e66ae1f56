// The report's summary: per problem, per solver, the observed order, the max energy
// error at a common dt, the largest stable dt and the f-evaluations to reach 1e-6,
// gathered from the experiments' tables (whichever of them ran).
#pragma once

#include <vector>

#include "experiments/experiment.h"

namespace solverlab {

std::vector<ReportTable> summary_tables(const Tables& tables);

}  // namespace solverlab
