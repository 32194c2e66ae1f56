#include "experiments/suite.h"

#include <time.h>  // clock_gettime(CLOCK_THREAD_CPUTIME_ID)
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>  // sscanf
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <mutex>
#include <numeric>
#include <thread>

#include "support/output_file.h"
#include "support/parallel.h"
#include "support/build_info.h"  // solverlab_version()
#include "support/errors.h"
#include "support/format.h"
#include "support/interrupt.h"
#include "support/names.h"

namespace solverlab {

namespace fs = std::filesystem;

std::vector<ListedCase> list_cases(const SuiteConfig& config, const std::vector<std::string>& only,
                                   const std::vector<Experiment>& experiments) {
  for (const auto& name : only) find_experiment(name);  // unknown names fail here
  std::vector<ListedCase> all;
  for (const auto& e : experiments) {
    if (!only.empty() && std::find(only.begin(), only.end(), e.name) == only.end()) continue;
    for (auto& c : e.cases(config)) all.push_back({&e, std::move(c)});
  }
  return all;
}

std::string case_path(const std::string& id) {
  std::string safe;
  for (char c : id) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '-' ||
                             c == '.' || c == '=' || c == '_')
                                ? c
                                : '_';
  return "cases/" + safe + ".csv";
}

void write_manifest(const std::string& dir, const Manifest& m, const std::string& name) {
  OutputFile out(dir + "/" + name);
  std::ostream& o = out.stream();
  o << "solverlab-suite 1\nversion=" << m.version << "\nquick=" << (m.quick ? 1 : 0) << "\nonly=";
  for (size_t i = 0; i < m.only.size(); ++i) o << (i ? "," : "") << m.only[i];
  o << "\nshard=" << m.shard_index << "/" << m.shard_count;
  if (!m.plan.empty()) o << "\nplan=" << m.plan;
  o << "\ncases=" << m.case_ids.size() << "\n";
  for (size_t k = 0; k < m.case_ids.size(); ++k) {
    o << "case " << m.case_ids[k];
    if (k < m.case_rows.size() && m.case_rows[k] >= 0) o << "\trows=" << m.case_rows[k];
    o << "\n";
  }
  out.commit();
}

Manifest read_manifest(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  std::ifstream in(path);
  if (!in) throw UsageError("'" + dir + "' is not a suite output folder (no suite.manifest)");
  Manifest m;
  std::string line;
  long declared = -1;
  int number = 0;
  auto bad = [&](const std::string& what) {
    throw UsageError(path + ":" + std::to_string(number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != "solverlab-suite 1") bad("not a solverlab suite manifest");
      continue;
    }
    if (line.rfind("case ", 0) == 0) {
      const auto tab = line.find("\trows=");
      m.case_ids.push_back(line.substr(5, tab == std::string::npos ? std::string::npos : tab - 5));
      long rows = -1;
      if (tab != std::string::npos) {
        char tail = 0;
        if (std::sscanf(line.c_str() + tab + 6, "%ld%c", &rows, &tail) != 1 || rows < 0) bad("bad row count");
      }
      m.case_rows.push_back(rows);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) bad("expected key=value");
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "version") {
      m.version = value;
    } else if (key == "quick") {
      m.quick = value == "1";
    } else if (key == "only") {
      if (!value.empty()) m.only = split_list(value);
    } else if (key == "shard") {
      if (std::sscanf(value.c_str(), "%d/%d", &m.shard_index, &m.shard_count) != 2) bad("bad shard");
    } else if (key == "plan") {
      m.plan = value;
    } else if (key == "cases") {
      declared = std::stol(value);
    } else {
      bad("unknown key '" + key + "'");
    }
  }
  if (declared < 0 || declared != long(m.case_ids.size()))
    throw UsageError(path + ": truncated (case list incomplete)");
  return m;
}

namespace {

long write_case(const std::string& dir, const Case& c, const std::vector<CsvRow>& rows) {
  const std::string path = dir + "/" + case_path(c.id);
  fs::create_directories(fs::path(path).parent_path());
  OutputFile out(path);
  out.stream() << csv_line(c.header) << "\n";
  for (const auto& row : rows) {
    if (row.size() != c.header.size())
      throw std::logic_error("case " + c.id + " gave a row of " + std::to_string(row.size()) +
                             " fields for a header of " + std::to_string(c.header.size()));
    out.stream() << csv_line(row) << "\n";
  }
  out.commit();
  return long(rows.size());
}

// CPU seconds used by the calling thread so far: a case's cost without the time it spent
// waiting (a work-precision timing case waits for its sweep, which another case runs).
double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Progress: on a terminal the suite's live line (cases done of all, ETA); otherwise one
// line per finished experiment; nothing with --quiet.
class Progress {
 public:
  // weight: the cases' expected seconds together (the live line's ETA weighs each case);
  // figures: the expected seconds of drawing the figures after them (0: none drawn).
  Progress(const std::vector<ListedCase>& cases, const SuiteOptions& o, double weight, double figures)
      : line_(o.progress), quiet_(o.quiet) {
    for (const auto& c : cases) {
      if (totals_.empty() || totals_.back().first != c.experiment->name)
        totals_.push_back({c.experiment->name, 0});
      totals_.back().second++;
    }
    done_.assign(totals_.size(), 0);
    if (line_) {
      line_->stage("cases", long(cases.size()), weight);
      if (figures > 0) line_->reserve(figures);
    }
  }
  void finished(const std::string& experiment, double weight) {
    if (line_ && line_->live()) return line_->advance(experiment, weight);
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < totals_.size(); ++i) {
      if (totals_[i].first != experiment || ++done_[i] != totals_[i].second || quiet_) continue;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      std::cerr << experiment << ": " << totals_[i].second << " cases done, " << format_fixed(s, 1) << " s\n";
    }
  }

 private:
  ProgressLine* line_;
  bool quiet_;
  std::vector<std::pair<std::string, int>> totals_;
  std::vector<int> done_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

std::vector<const ListedCase*> longest_first(std::vector<const ListedCase*> cases, const CaseSeconds& seconds) {
  std::vector<std::pair<double, const ListedCase*>> by_cost;  // each case's cost looked up once
  for (const auto* c : cases) {
    const std::optional<double> s = seconds ? seconds(c->item.id) : std::nullopt;
    by_cost.push_back({s ? *s : std::numeric_limits<double>::infinity(), c});
  }
  std::stable_sort(by_cost.begin(), by_cost.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t k = 0; k < cases.size(); ++k) cases[k] = by_cost[k].second;
  return cases;
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

}  // namespace

CaseSeconds with_estimates(const std::vector<const ListedCase*>& cases, const CaseSeconds& recorded) {
  std::map<std::string, std::vector<double>> by_experiment;
  std::vector<double> all;
  for (const auto* c : cases)
    if (const auto s = recorded ? recorded(c->item.id) : std::nullopt) {
      by_experiment[c->experiment->name].push_back(*s);
      all.push_back(*s);
    }
  std::map<std::string, double> estimate;  // case id -> estimated seconds
  for (const auto* c : cases) {
    const auto it = by_experiment.find(c->experiment->name);
    if (it != by_experiment.end()) estimate[c->item.id] = median(it->second);
    else if (!all.empty()) estimate[c->item.id] = median(all);
  }
  return [recorded, estimate = std::move(estimate)](const std::string& id) -> std::optional<double> {
    if (const auto s = recorded ? recorded(id) : std::nullopt) return s;
    const auto it = estimate.find(id);
    if (it == estimate.end()) return std::nullopt;
    return it->second;
  };
}

namespace {

Manifest manifest_of(const SuiteOptions& o, const std::vector<ListedCase>& all) {
  Manifest manifest;
  manifest.plan = o.plan;
  manifest.version = solverlab_version();
  manifest.quick = o.config.quick;
  manifest.only = o.only;
  manifest.shard_index = o.shard_index;
  manifest.shard_count = o.shard_count;
  for (const auto& c : all) manifest.case_ids.push_back(c.item.id);
  return manifest;
}

bool same_run(const Manifest& a, const Manifest& b) {
  return a.quick == b.quick && a.only == b.only && a.shard_index == b.shard_index &&
         a.shard_count == b.shard_count && a.plan == b.plan && a.case_ids == b.case_ids;
}

// A case file written by an earlier, interrupted run of the same suite: complete (it was
// renamed into place only when whole) and with the header this case writes.
// Returns its data rows, or -1.
long finished_case(const std::string& dir, const Case& c) {
  std::ifstream in(dir + "/" + case_path(c.id));
  std::string line;
  if (!in || !std::getline(in, line) || line != csv_line(c.header)) return -1;
  long rows = 0;
  while (std::getline(in, line)) ++rows;
  return rows;
}

}  // namespace

bool suite_started(const std::string& dir) {
  std::error_code ec;
  return fs::exists(dir + "/" + started_name, ec);
}

bool suite_finished(const std::string& dir) {
  std::error_code ec;
  return fs::exists(dir + "/suite.manifest", ec) && !suite_started(dir);
}

void check_resumable(const SuiteOptions& o) {
  if (!suite_started(o.out))
    throw UsageError("suite: --resume: '" + o.out + "' holds no interrupted suite" +
                     (suite_finished(o.out) ? " (its suite finished; pass --force to replace it)"
                                            : "; run without --resume"));
  const Manifest was = read_manifest(o.out, started_name);
  const auto all = list_cases(o.config, o.only, o.experiments ? *o.experiments : experiment_registry());
  if (!same_run(was, manifest_of(o, all)))
    throw UsageError("suite: --resume: '" + o.out + "' was started with other options (--quick, --only, --plan " +
                     "or --shard, or another case list); give the same ones, or --force to start over");
}

void remove_suite_result(const std::string& dir) {
  std::error_code ec;
  std::vector<std::string> names = {"suite.manifest", "suite.timings", started_name, "plan.json", "cases",
                                    "index.html", "report.md", "solvers"};
  // The experiments' folders of the earlier result, as its manifest lists them.
  for (const std::string& manifest : {std::string("suite.manifest"), started_name}) {
    if (!fs::exists(dir + "/" + manifest, ec)) continue;
    try {
      for (const auto& id : read_manifest(dir, manifest).case_ids) {
        const std::string experiment = id.substr(0, id.find('/'));
        if (!experiment.empty() && experiment != "." && experiment != ".." && experiment != "performance")
          names.push_back(experiment);
      }
    } catch (const UsageError&) {  // an unreadable manifest: its fixed names only
    }
  }
  for (const auto& name : names) fs::remove_all(dir + "/" + name, ec);
}

int run_suite(const SuiteOptions& o) {
  const auto all = list_cases(o.config, o.only, o.experiments ? *o.experiments : experiment_registry());
  Manifest manifest = manifest_of(o, all);
  // Until the report is written (the command removes it), the folder holds a suite in
  // progress, which --resume continues and a plain rerun replaces.
  write_manifest(o.out, manifest, started_name);

  std::vector<const ListedCase*> mine;
  for (size_t k = 0; k < all.size(); ++k)
    if (int(k % size_t(o.shard_count)) == o.shard_index - 1) mine.push_back(&all[k]);
  const std::vector<const ListedCase*> listed = mine;
  const CaseSeconds case_seconds = with_estimates(
      mine, o.case_seconds ? o.case_seconds : [quick = o.config.quick](const std::string& id) {
        return recorded_case_seconds(id, quick);
      });
  mine = longest_first(std::move(mine), case_seconds);

  // Each case's expected seconds, for the ETA: its recorded or estimated cost (1 s when
  // nothing is recorded at all).
  std::vector<double> expected;
  for (const auto* c : mine) expected.push_back(case_seconds(c->item.id).value_or(1.0));
  std::vector<ListedCase> selected;
  for (const auto* c : listed) selected.push_back(*c);
  // The figures come after the cases, their number decided by the tables: reserved by the
  // tables there will be (a shard draws none).
  std::set<std::string> tables;
  for (const auto* c : mine) tables.insert(c->item.table);
  const double figures = o.shard_count == 1 ? double(tables.size()) * figures_per_table_estimate * figure_seconds_estimate : 0;
  Progress progress(selected, o, std::accumulate(expected.begin(), expected.end(), 0.0), figures);
  std::atomic<int> errors{0};
  std::mutex error_mutex;
  std::vector<std::pair<double, double>> seconds(mine.size(), {0.0, 0.0});  // CPU, wall
  std::vector<long> rows(mine.size(), -1);
  run_in_parallel(mine.size(), o.jobs, [&](size_t k) {
    const ListedCase& c = *mine[k];
    const double cpu0 = thread_cpu_seconds();
    const auto wall0 = std::chrono::steady_clock::now();
    try {
      const long reused = o.resume ? finished_case(o.out, c.item) : -1;
      rows[k] = reused >= 0 ? reused : write_case(o.out, c.item, c.item.run());
    } catch (const EnvironmentError& e) {
      // A full disk or a lost folder fails every case after it alike: the suite stops at
      // the first, said once with the system's reason (the pool's tasks must not throw).
      exit_removing_temporaries(exit_environment_failure, std::string("solverlab: error: ") + e.what() + "\n");
    } catch (const fs::filesystem_error& e) {  // creating the case's folder
      exit_removing_temporaries(exit_environment_failure, std::string("solverlab: error: ") + e.what() + "\n");
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(error_mutex);
      std::cerr << "solverlab: internal error in case " << c.item.id << ": " << e.what() << "\n";
      ++errors;
    }
    seconds[k] = {thread_cpu_seconds() - cpu0,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()};
    progress.finished(c.experiment->name, expected[k]);
  });
  {  // what each case cost, in listing order (scripts/record-case-seconds.sh reads it)
    std::map<const ListedCase*, std::pair<double, double>> by_case;
    for (size_t k = 0; k < mine.size(); ++k) by_case[mine[k]] = seconds[k];
    OutputFile t(o.out + "/suite.timings");
    t.stream() << "case\tcpu_seconds\twall_seconds\n";
    for (const auto* c : listed)
      t.stream() << c->item.id << "\t" << format_fixed(by_case[c].first, 4) << "\t"
                 << format_fixed(by_case[c].second, 4) << "\n";
    t.commit();
  }
  {  // each case's row count, by its place in the listing
    std::map<std::string, long> by_id;
    for (size_t k = 0; k < mine.size(); ++k) by_id[mine[k]->item.id] = rows[k];
    manifest.case_rows.assign(manifest.case_ids.size(), -1);
    for (size_t k = 0; k < manifest.case_ids.size(); ++k)
      if (by_id.count(manifest.case_ids[k])) manifest.case_rows[k] = by_id[manifest.case_ids[k]];
  }
  write_manifest(o.out, manifest);  // last: a folder without one is not a finished shard
  return errors;
}

}  // namespace solverlab
