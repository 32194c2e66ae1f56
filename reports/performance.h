// The performance section of the report: solverlab_bench's Google Benchmark CSV
// (scripts/bench.sh writes it) turned into a tidy table and log-log figures of time per
// step against the rope-chain's size, with the memory-bandwidth bound of each method.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace solverlab {

// State-sized array passes (reads + writes) one step of each hand-written method needs at
// least, f counted as reading s and writing sdot (2): the byte model of the bandwidth
// bound. 0 when there is none (implicit-euler: Newton and LU dominate).
double state_passes_per_step(const std::string& solver);

// One row per step benchmark (medians over the repetitions when there are any; CPU time):
//   solver, pair (the hand-written solver it is compared with), library, problem, n, dim, ns_per_step, f_per_step, f_ns, overhead
//   (= ns_per_step / (f_per_step f_ns)), ns_per_f, ratio (to the hand-written solver of the
//   same problem and n: ns_per_step when both count the same f per step or the pair is
//   implicit, else ns_per_f; > 1 means the hand-written solver is faster),
//   triad_gbps (the triad on state-sized arrays), state_passes, bound_ns
//   (= state_passes 8 dim / triad bandwidth), bandwidth_fraction (= bound_ns / ns_per_step).
// Also one row per inverse-mass benchmark (solver "inverse-mass", library "mass" or
// "inverse", ns_per_step = ns per f). nullopt when the file is missing or unreadable.
std::optional<CsvTable> performance_table(const std::string& bench_csv_path);

// Time per step against n on rope-chain, log-log, one figure per hand-written solver with
// its library counterparts, the f-evaluations alone and the bandwidth bound. The figures
// read the table named bench.name (write it as bench.name + ".csv" beside them).
std::vector<Figure> performance_figures(const CsvTable& bench);

}  // namespace solverlab
