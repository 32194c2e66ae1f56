// Helpers for tests that run `solverlab suite`: a suite output shared by every test
// process of one build (ctest runs each test in its own process, so an in-process fixture
// would run the suite once per test), the data tables of a suite folder, file checks.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/csv.h"
#include "experiments/experiment.h"
#include "tests/cli_helpers.h"

namespace solverlab::testing {

namespace fs = std::filesystem;

struct SuiteOutput {
  std::string dir;
  int exit_code = -1;
  std::string err;
};

// Runs the binary with PATH set to `path` (e.g. without gnuplot, or with a fake one).
inline CliResult run_with_path(const std::string& path, const std::string& arguments) {
  const std::string base = work_dir() + "/path_run";
  const std::string command = "PATH='" + path + "' " + SOLVERLAB_BINARY + " " + arguments + " >" +
                              base + ".out 2>" + base + ".err";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  return r;
}

// A new empty folder in the process's working folder, named by a relative path, as a user
// would name it.
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = "out/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs `solverlab suite ARGS --out DIR` once per build of the binary and hands every later
// caller (in any test process) the same folder: DIR is under the build tree, keyed by
// `name`; a lock serialises concurrent ctest processes; a stamp of the binary's size and
// mtime and of the arguments decides whether the folder is current. Read it, never write.
inline SuiteOutput cached_suite(const std::string& name, const std::string& args) {
  const std::string cache = SOLVERLAB_TEST_CACHE;
  fs::create_directories(cache);
  const int lock = ::open((cache + "/" + name + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  if (lock >= 0) ::flock(lock, LOCK_EX);
  struct stat st {};
  ::stat(SOLVERLAB_BINARY, &st);
  const std::string stamp = std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) +
                            "." + std::to_string(st.st_mtim.tv_nsec) + " " + args + "\n";
  SuiteOutput r;
  r.dir = cache + "/" + name;  // read by absolute path; written by the suite as a relative one
  const std::string stamp_file = cache + "/" + name + ".stamp";
  if (read_file(stamp_file) == stamp) {
    r.exit_code = std::stoi(read_file(stamp_file + ".code"));
    r.err = read_file(stamp_file + ".err");
  } else {
    fs::remove_all(r.dir);
    const CliResult c = run_cli_in(cache, "suite " + args + " --out " + name);
    r.exit_code = c.exit_code;
    r.err = c.err;
    std::ofstream(stamp_file + ".code") << r.exit_code;
    std::ofstream(stamp_file + ".err") << r.err;
    std::ofstream(stamp_file) << stamp;
  }
  if (lock >= 0) ::close(lock);  // releases the lock
  return r;
}

// The quick convergence suite with one job: the reference of the equality tests.
inline const SuiteOutput& convergence_reference() {
  static const SuiteOutput r = cached_suite("convergence-jobs1", "--quick --only convergence --jobs 1");
  return r;
}

// Every assembled data table of a suite folder (DIR/<experiment>/<table>.csv), by relative
// path, except the experiments' timing tables (wall-clock times differ run to run).
inline std::map<std::string, std::string> data_tables(const std::string& dir) {
  std::map<std::string, std::string> tables;
  for (const auto& e : experiment_registry()) {
    const fs::path folder = fs::path(dir) / e.name;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const fs::path p = entry.path();
      if (p.extension() != ".csv") continue;
      const std::string stem = p.stem().string();
      if (std::find(e.timing_tables.begin(), e.timing_tables.end(), stem) != e.timing_tables.end())
        continue;
      tables[e.name + "/" + p.filename().string()] = read_file(p.string());
    }
  }
  return tables;
}

// Every regular file under dir, as paths relative to it.
inline std::vector<std::string> files_under(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), dir).string());
  std::sort(files.begin(), files.end());
  return files;
}

inline bool is_png(const std::string& path) {
  const std::string bytes = read_file(path);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// A minimal XML well-formedness check: every start tag is closed by the matching end
// tag in order, one root element, attribute values quoted; comments, CDATA, processing
// instructions and the doctype are skipped. Returns "" or what is wrong.
inline std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  int roots = 0;
  for (size_t i = 0; i < text.size();) {
    if (text[i] != '<') {
      ++i;
      continue;
    }
    auto skip = [&](const char* start, const char* end) {
      if (text.compare(i, std::char_traits<char>::length(start), start) != 0) return false;
      const auto e = text.find(end, i);
      i = e == std::string::npos ? text.size() + 1 : e + std::char_traits<char>::length(end);
      return true;
    };
    if (skip("<!--", "-->") || skip("<![CDATA[", "]]>") || skip("<?", "?>") || skip("<!", ">")) {
      if (i > text.size()) return "unterminated comment, CDATA or declaration";
      continue;
    }
    size_t j = i + 1;
    char quote = 0;
    for (; j < text.size() && (quote || text[j] != '>'); ++j)
      if (quote ? text[j] == quote : (text[j] == '"' || text[j] == '\'')) quote = quote ? 0 : text[j];
    if (j >= text.size()) return "unterminated tag at offset " + std::to_string(i);
    std::string tag = text.substr(i + 1, j - i - 1);
    i = j + 1;
    const bool closing = !tag.empty() && tag[0] == '/';
    const bool self_closing = !tag.empty() && tag.back() == '/';
    const std::string name = tag.substr(closing ? 1 : 0, tag.find_first_of(" \t\r\n/>", 1) - (closing ? 1 : 0));
    if (name.empty()) return "empty tag name";
    if (closing) {
      if (open.empty() || open.back() != name) return "</" + name + "> does not close <" +
                                                        (open.empty() ? "" : open.back()) + ">";
      open.pop_back();
    } else if (!self_closing) {
      if (open.empty()) ++roots;
      open.push_back(name);
    } else if (open.empty()) {
      ++roots;
    }
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

// The tables of one experiment as the report assembled them (DIR/<experiment>/*.csv).
inline Tables tables_of(const std::string& dir, const Experiment& e) {
  Tables tables;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir + "/" + e.name, ec))
    if (entry.path().extension() == ".csv") {
      CsvTable t = read_csv(entry.path().string());
      tables[t.name] = t;
    }
  return tables;
}

// The report's HTML pages (reports/pages.h): the index, the summary, one page per
// experiment, the cards' list and every card (solvers/NAME.html), as paths relative to DIR,
// sorted.
inline std::vector<std::string> report_pages(const std::string& dir) {
  std::vector<std::string> pages;
  for (const std::string folder : {"", "solvers/"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir + "/" + folder, ec))
      if (e.is_regular_file() && e.path().extension() == ".html") pages.push_back(folder + e.path().filename().string());
  }
  std::sort(pages.begin(), pages.end());
  return pages;
}

// The report's top-level pages, one after the other (the text a test searches).
inline std::string report_html(const std::string& dir) {
  std::string all;
  for (const auto& page : report_pages(dir))
    if (page.find('/') == std::string::npos) all += read_file(dir + "/" + page);
  return all;
}

}  // namespace solverlab::testing
