// The rows of a Google Benchmark JSON file (`--benchmark_out=FILE
// --benchmark_out_format=json`): its "benchmarks" array, each object flattened to its
// string and number fields (nested values skipped). The "context" preamble is read and
// ignored. A minimal reader for that one format, not a general JSON parser.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace solverlab {

struct BenchRow {
  std::map<std::string, std::string> text;  // strings and booleans ("true"/"false")
  std::map<std::string, double> number;
};

// Throws UsageError naming the file and the offset when it is not such a file.
std::vector<BenchRow> read_benchmark_json(const std::string& path);

}  // namespace solverlab
