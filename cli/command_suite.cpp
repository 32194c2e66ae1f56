// `solverlab suite [--quick] [--only EXPERIMENT,...] [--jobs N] [--shard I/N] --out DIR [--force]`
// runs the experiments (experiments/suite.h) and, unless sharded, builds the report
// (reports/report.h). `solverlab report --from DIR [DIR...] [--out DIR]` rebuilds the
// report from the CSVs alone, merging the shards of one suite.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/metrics/convergence.h"
#include "support/interrupt.h"
#include "experiments/suite.h"
#include "reports/report.h"
#include "support/errors.h"

namespace solverlab {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  for (size_t start = 0; start <= text.size();) {
    const auto comma = text.find(',', start);
    names.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

// The output folder must be creatable and writable, and not hold an earlier result
// unless --force says it may be overwritten.
void prepare_output(const std::string& out, bool force) {
  std::error_code ec;
  if (fs::exists(out / fs::path("suite.manifest")) && !force)
    throw UsageError("'" + out + "' already holds a suite result; pass --force to overwrite it");
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out) || ::access(out.c_str(), W_OK) != 0)
    throw UsageError("cannot create or write the output folder '" + out + "'");
  if (force) {
    fs::remove(out / fs::path("suite.manifest"), ec);
    fs::remove_all(out / fs::path("cases"), ec);
    // Temporaries a killed (SIGKILL) earlier run could not remove.
    std::vector<fs::path> stale;
    for (auto it = fs::recursive_directory_iterator(out, ec); !ec && it != fs::end(it); it.increment(ec))
      if (it->is_regular_file() && is_temporary_name(it->path().string())) stale.push_back(it->path());
    for (const auto& p : stale) fs::remove(p, ec);
  }
}

}  // namespace

int command_suite(const Args& args) {
  Arguments a(args, "suite", {"only", "jobs", "shard", "out"}, {"quick", "force"});
  a.expect_positionals(0);
  SuiteOptions o;
  o.config.quick = a.has("quick");
  o.force = a.has("force");
  if (auto only = a.value("only")) o.only = split_names(*only);
  const long cores = std::max(1u, std::thread::hardware_concurrency());
  o.jobs = int(a.integer("jobs", cores, 1));
  if (auto shard = a.value("shard")) {
    char tail = 0;
    if (std::sscanf(shard->c_str(), "%d/%d%c", &o.shard_index, &o.shard_count, &tail) != 2 ||
        o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
      throw UsageError("suite: --shard='" + *shard + "' must be I/N with 1 <= I <= N");
  }
  o.out = a.required("out");
  list_cases(o.config, o.only);  // unknown experiments are refused before anything is written
  prepare_output(o.out, o.force);
  const int errors = run_suite(o);
  if (errors > 0) {
    std::cerr << "solverlab: " << errors << " case(s) failed with internal errors\n";
    return 1;
  }
  if (o.shard_count > 1) {
    std::cerr << "shard " << o.shard_index << "/" << o.shard_count << " written to " << o.out
              << "; merge with: solverlab report --from DIR1 ... DIRN --out DIR\n";
    return 0;
  }
  const int code = build_report({{o.out}, o.out});
  std::cerr << "report: " << o.out << "/index.html, " << o.out << "/report.md\n";
  return code;
}

int command_report(const Args& args) {
  Arguments a(args, "report", {"from", "out"}, {"force"});
  ReportOptions o;
  o.from = a.all("from");
  for (const auto& p : a.positionals()) o.from.push_back(p);
  if (o.from.empty()) throw UsageError("report: --from DIR [DIR...] is required");
  o.out = a.value("out").value_or("");
  // Writing over an existing report needs --force, like any other overwrite, also when it
  // is the source folder's own report (`report --from X`, `report --from X --out X`); so
  // does writing into another suite's folder.
  if (!a.has("force")) {
    const std::string out = o.out.empty() ? o.from[0] : o.out;
    std::error_code ec;
    bool is_source = false;
    for (const auto& from : o.from) is_source = is_source || fs::equivalent(from, out, ec);
    for (const char* name : {"index.html", "report.md", "suite.manifest"})
      if ((!is_source || std::string(name) != "suite.manifest") && fs::exists(out / fs::path(name)))
        throw UsageError("report: '" + out + "' already holds " + name +
                         "; pass --force to overwrite it");
  }
  const int code = build_report(o);
  std::cerr << "report: " << (o.out.empty() ? o.from[0] : o.out) << "/index.html\n";
  return code;
}

}  // namespace solverlab
