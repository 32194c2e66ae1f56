#include "reports/summary.h"

namespace solverlab {

std::vector<ReportTable> summary_tables(const Tables&) { return {}; }

}  // namespace solverlab
