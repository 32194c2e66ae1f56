// What the repository's comments and documents cite must be there: every repository file
// path a comment or a document names exists, every quotation of a document is in it, and no
// comment cites "issue N" (the project's tracker is not part of the repository: a comment
// says why in its own words, or cites a file, a paper or a commit).
//
// Scanned: the comments of C++ sources (// and /* */), of CMake files and shell scripts (#),
// and the whole text of README.md and docs/*.md. A path is one that starts at a top-level
// folder of the repository (support/format.h, docs/architecture.md) and ends in a file
// extension; "experiments/scene_uses/<scene>.cpp" or "DIR/cases/x.csv" are not paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/source_scan.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

// Citations excused from the checks (file, the cited text), while a change that moves files is
// merged in steps; empty on main. A line whose citation is gone fails (StaleExceptions).
const std::set<std::pair<std::string, std::string>> fixed_after_the_merges = {
};

// Files the README tells a reader to create (its walkthroughs): cited before they exist.
const std::set<std::string> written_by_the_reader = {
    "problems/planar_pendulum.cpp", "experiments/scene_uses/planar_pendulum.cpp", "solvers/ralston.cpp"};

const fs::path root = SOLVERLAB_SOURCE_DIR;

bool skipped_folder(const fs::path& p) {
  const std::string name = p.filename().string();
  return name == "build" || name == ".git" || (name.size() > 1 && name[0] == '.' && name != ".ci");
}

// The scanned files, relative to the root.
std::vector<std::string> scanned_files() {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && skipped_folder(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string rel = fs::relative(it->path(), root).string(), ext = it->path().extension().string();
    const bool doc = rel == "README.md" || (rel.rfind("docs/", 0) == 0 && ext == ".md");
    if (doc || ext == ".cpp" || ext == ".h" || ext == ".inc" || ext == ".cmake" || ext == ".sh" ||
        it->path().filename() == "CMakeLists.txt" || rel.rfind(".ci/", 0) == 0)
      out.push_back(rel);
  }
  return out;
}

// The comments of C++ source, one line each, markers removed (string and character literals
// skipped, so that "//" in a string is not a comment).
std::string cpp_comments(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "//") == 0) {
      const size_t end = std::min(s.find('\n', i), s.size());
      out += s.substr(i + 2, end - i - 2) + "\n";
      i = end;
    } else if (s.compare(i, 2, "/*") == 0) {
      const size_t end = std::min(s.find("*/", i + 2), s.size());
      out += s.substr(i + 2, end - i - 2) + "\n";
      i = end + 1;
    } else if (s[i] == '\'' ) {
      i += i + 1 < s.size() && s[i + 1] == '\\' ? 3 : 2;
    } else if (s[i] == '"') {
      if (i > 0 && s[i - 1] == 'R' && s.compare(i, 2, "\"(") == 0) {  // R"(...)"
        i = std::min(s.find(")\"", i), s.size()) + 1;
        continue;
      }
      for (++i; i < s.size() && s[i] != '"'; ++i)
        if (s[i] == '\\') ++i;
    }
  }
  return out;
}

// The # comments of a CMake file or a shell script (whole lines, or after " # ").
std::string hash_comments(const std::string& s) {
  std::string out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) {
    const size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '#') out += line.substr(first + 1) + "\n";
    else if (const size_t at = line.find(" # "); at != std::string::npos) out += line.substr(at + 3) + "\n";
  }
  return out;
}

// What a file cites from: its comments, or a document's whole text.
std::string cited_text(const std::string& rel) {
  const std::string text = read_text(root / rel);
  const std::string ext = fs::path(rel).extension().string();
  if (ext == ".md") return text;
  if (ext == ".cpp" || ext == ".h" || ext == ".inc") return cpp_comments(text);
  return hash_comments(text);
}

// Runs of white space (and a comment's line breaks with their markers) as one space.
std::string one_line(const std::string& s) {
  return std::regex_replace(s, std::regex(R"(\s*\n\s*(//|#)?\s*|\s+)"), " ");
}

// Lower case, without Markdown's '`' and '*'.
std::string plain(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != '`' && c != '*') out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

struct Citation {
  std::string file, cited;
};

std::vector<Citation> missing_paths() {
  const std::regex path(
      R"((^|[^\w./-])((support|problems|solvers|experiments|reports|cli|tests|docs|scripts|cmake|examples|benchmarks|fuzz|\.ci)/[\w./-]*\w\.(cpp|h|inc|cmake|sh|md|txt|json|py|yml|csv))(?![\w/]))");
  std::vector<Citation> out;
  for (const auto& file : scanned_files()) {
    const std::string text = cited_text(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), path); it != std::sregex_iterator(); ++it) {
      const std::string cited = (*it)[2];
      if (!fs::exists(root / cited) && !written_by_the_reader.count(cited)) out.push_back({file, cited});
    }
  }
  return out;
}

std::vector<Citation> issue_numbers() {
  const std::regex issue(R"(\b[Ii]ssues? #?[0-9]+)");
  std::vector<Citation> out;
  for (const auto& file : scanned_files()) {
    const std::string text = cited_text(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), issue); it != std::sregex_iterator(); ++it)
      out.push_back({file, (*it).str()});
  }
  return out;
}

std::string listed(const std::vector<Citation>& all) {
  std::string out;
  for (const auto& c : all)
    if (!fixed_after_the_merges.count({c.file, c.cited})) out += "\n  " + c.file + ": " + c.cited;
  return out;
}

TEST(CommentReferences, EveryCitedRepositoryFileExists) {
  EXPECT_GT(scanned_files().size(), 300u);
  const std::string found = listed(missing_paths());
  EXPECT_EQ(found, "") << "cited files that are not in the repository:" << found;
}

TEST(CommentReferences, NoCommentCitesAnIssueNumber) {
  const std::string found = listed(issue_numbers());
  EXPECT_EQ(found, "") << "comments citing the tracker (say why, or cite a file, paper or commit):" << found;
}

// Quotations of a document, `docs/<name>.md: "..."` or `(docs/<name>.md, "...")`, that are not
// in that document (letter case and Markdown's emphasis and code marks aside: a quotation may
// start a sentence the document continues, and a comment writes no Markdown).
std::vector<Citation> missing_quotations(int& quotations) {
  const std::regex quote(R"(((docs/[\w-]+\.md)|README\.md)[,:]? \(?"([^"]+)\")");
  std::vector<Citation> out;
  quotations = 0;
  for (const auto& file : scanned_files()) {
    if (fs::path(file).extension() == ".md") continue;
    const std::string text = one_line(cited_text(file));
    for (auto it = std::sregex_iterator(text.begin(), text.end(), quote); it != std::sregex_iterator(); ++it) {
      ++quotations;
      const std::string doc = (*it)[1], quoted = (*it)[3];
      if (plain(one_line(read_text(root / doc))).find(plain(quoted)) == std::string::npos) out.push_back({file, quoted});
    }
  }
  return out;
}

TEST(CommentReferences, EveryQuotationOfADocumentIsInIt) {
  int quotations = 0;
  const std::string found = listed(missing_quotations(quotations));
  EXPECT_GE(quotations, 8);
  EXPECT_EQ(found, "") << "quotations that are not in the document they cite:" << found;
}

// The exceptions above are the citations still there: one that was fixed is deleted from
// the list, so that the list shrinks to empty.
TEST(CommentReferences, StaleExceptions) {
  std::set<std::pair<std::string, std::string>> present;
  for (const auto& c : missing_paths()) present.insert({c.file, c.cited});
  for (const auto& c : issue_numbers()) present.insert({c.file, c.cited});
  int quotations = 0;
  for (const auto& c : missing_quotations(quotations)) present.insert({c.file, c.cited});
  std::string stale;
  for (const auto& e : fixed_after_the_merges)
    if (!present.count(e)) stale += "\n  " + e.first + ": " + e.second;
  EXPECT_EQ(stale, "") << "fixed: delete from fixed_after_the_merges (tests/comment_references_test.cpp):" << stale;
}

// The scanners find what they are for, and only that.
TEST(CommentReferences, TheScannersFindCommentsPathsAndIssues) {
  const std::string comments = cpp_comments("int a; // see support/format.h\nf(\"// not a comment\"); /* b */");
  EXPECT_EQ(comments, " see support/format.h\n b \n");
  EXPECT_EQ(hash_comments("set(x) # why\n# a line\necho \"#no\"\n"), "why\n a line\n");
  EXPECT_EQ(one_line("a\n  // b\n# c"), "a b c");
}

}  // namespace
}  // namespace solverlab
