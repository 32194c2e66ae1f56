// Scans the experiments' and reports' sources for names (solvers, scenes) written as string
// literals: groupings and scene choices must come from declarations (experiments/suite_use.h, SolverProperties), so a name
// there is a hand-made list. Comments are skipped; the claims (experiments/claims/) are about
// named methods and are not scanned.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace solverlab {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The string literals of C++ source, comments removed first ("..." with escapes; a
// character literal is skipped so that '"' does not open one).
inline std::vector<std::string> string_literals(const std::string& source) {
  std::vector<std::string> literals;
  for (size_t i = 0; i < source.size(); ++i) {
    const char c = source[i];
    if (c == '/' && i + 1 < source.size() && source[i + 1] == '/') {
      i = source.find('\n', i);
      if (i == std::string::npos) break;
    } else if (c == '/' && i + 1 < source.size() && source[i + 1] == '*') {
      i = source.find("*/", i + 2);
      if (i == std::string::npos) break;
      ++i;
    } else if (c == '\'') {
      i += source[i + 1] == '\\' ? 3 : 2;
    } else if (c == '"') {
      std::string text;
      for (++i; i < source.size() && source[i] != '"'; ++i) {
        if (source[i] == '\\') text += source[i++];
        text += source[i];
      }
      literals.push_back(text);
    }
  }
  return literals;
}

// `name` as a whole word of `text`: not inside a longer name (letters, digits, '-').
inline bool holds_name(const std::string& text, const std::string& name) {
  const auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-'; };
  for (size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool starts = at == 0 || !part(text[at - 1]);
    const bool ends = at + name.size() == text.size() || !part(text[at + name.size()]);
    if (starts && ends) return true;
  }
  return false;
}

// Every literal of experiments/, experiments/metrics/ and reports/ (files not in `exceptions`,
// paths relative to the source root) holding one of `names` as a word: "" when none does.
inline std::string names_in_experiments_and_reports(const std::vector<std::string>& names,
                                                     const std::set<std::string>& exceptions) {
  namespace fs = std::filesystem;
  const fs::path root = SOLVERLAB_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const char* folder : {"experiments", "experiments/metrics", "reports"})
    for (const auto& f : fs::directory_iterator(root / folder))
      if (f.path().extension() == ".cpp" || f.path().extension() == ".h") files.push_back(f.path());
  EXPECT_GE(files.size(), 30u);
  std::string found;
  for (const auto& file : files) {
    const std::string relative = fs::relative(file, root).string();
    if (exceptions.count(relative)) continue;
    for (const auto& literal : string_literals(read_text(file)))
      for (const auto& name : names)
        if (holds_name(literal, name)) found += "\n  " + relative + ": \"" + literal + "\" names " + name;
  }
  return found;
}

}  // namespace solverlab
