// solverlab_bench_summary CSV: the ratios of docs/performance.md from solverlab_bench's CSV, as a
// markdown table (scripts/bench.sh prints it; docs/performance.md is made from it), and
// the tidy table (reports/performance.h) as CSV with --tidy FILE.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "support/csv.h"
#include "reports/gnuplot.h"
#include "reports/performance.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: solverlab_bench_summary BENCH.csv [--tidy DIR/performance.csv (and figures in DIR)]\n";
    return 2;
  }
  const auto t = solverlab::performance_table(argv[1]);
  if (!t) {
    std::cerr << "solverlab_bench_summary: cannot read '" << argv[1] << "'\n";
    return 1;
  }
  if (argc >= 4 && std::string(argv[2]) == "--tidy") {
    std::ofstream out(argv[3]);
    out << solverlab::csv_line(t->header) << "\n";
    for (const auto& row : t->rows) out << solverlab::csv_line(row) << "\n";
    out.close();
    // The figures beside the tidy table (they read it as performance.csv).
    const std::string path = argv[3], dir = path.substr(0, path.find_last_of('/'));
    for (const auto& f : solverlab::performance_figures(*t))
      if (!solverlab::draw_figure(dir, f).ok) std::cerr << "figure " << f.name << " not drawn\n";
  }
  const char* keep[] = {"solver", "pair", "library", "problem", "n", "ns_per_step", "f_per_step",
                        "overhead", "ratio", "bandwidth_fraction"};
  std::string head = "|", rule = "|";
  for (const char* k : keep) head += std::string(" ") + k + " |", rule += " --- |";
  std::cout << head << "\n" << rule << "\n";
  for (const auto& row : t->rows) {
    std::string line = "|";
    for (const char* k : keep) {
      std::string v = row[size_t(t->column(k))];
      if (v != "NA" && std::string(k) != "n" && std::string(k) != "solver" && std::string(k) != "pair" &&
          std::string(k) != "library" && std::string(k) != "problem") {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3g", std::stod(v));
        v = buf;
      }
      line += " " + v + " |";
    }
    std::cout << line << "\n";
  }
  return 0;
}
