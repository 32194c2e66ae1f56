// `solverlab report --from DIR [DIR...] [--out DIR [--force]]` rebuilds the report from a
// suite's CSVs alone (reports/report.h), merging the shards of one suite.
#include <filesystem>
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "reports/report.h"
#include "support/errors.h"

namespace solverlab {

namespace fs = std::filesystem;

void define_report(CLI::App& c) {
  add_values(c, "--from", "DIR...", "the suite output folder, or every shard's folder", true);
  add_option(c, "--out", "DIR", "where the report goes", "the first --from folder");
  add_switch(c, "--force", "overwrite an existing report");
  add_option(c, "--jobs", "N", "figures drawn in parallel", "the number of cores");
  add_examples(c, {"solverlab report --from out/suite --force",
                   "solverlab report --from out/s1 out/s2 --out out/merged   # the shards of suite --shard I/2"});
}

int command_report(const Arguments& a) {
  ReportOptions o;
  o.from = a.all("from");
  if (o.from.empty()) throw UsageError("report: --from DIR [DIR...] is required");
  o.out = a.value("out").value_or("");
  o.jobs = a.jobs();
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
