// How long each case of the built-in suite ran, as recorded in one full and one --quick run
// (experiments/case_seconds.inc: CPU seconds of the thread that ran it, from those runs'
// DIR/suite.timings; scripts/record-case-seconds.sh rewrites it). The suite starts its
// cases longest first by these and weighs its ETA with them (experiments/suite.h); they set
// the order work starts in, never a result. A case not recorded there (a new solver, a
// plan's case) has no value.
#pragma once

#include <optional>
#include <string>

namespace solverlab {

std::optional<double> recorded_case_seconds(const std::string& case_id, bool quick);

}  // namespace solverlab
