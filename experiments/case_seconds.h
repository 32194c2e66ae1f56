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

// What drawing one figure costs, roughly, in the seconds the cases are weighed in: 35 s of
// drawing (reports/) for the full suite's 110 figures, PNG and SVG, with --jobs 1 (this project's
// 2-core machine, 2026-12-22).
inline constexpr double figure_seconds_estimate = 0.3;
// Figures per data table, to reserve the figures' share of the suite's progress line before
// the tables that decide how many there are exist: 139 figures from 89 tables in a --quick
// run (2026-12-24). It moves the ETA only, never a count or a result.
inline constexpr double figures_per_table_estimate = 1.56;

}  // namespace solverlab
