#include "solvers/source_headers.h"

#include <algorithm>

namespace solverlab {

namespace {

struct GeneratedHeader {
  const char* file;
  const char* text;
};
// {file, opening comment} of every solver source file, generated from the files at build
// time (cmake/solver_headers.cmake; build/<preset>/generated/, on this file's include path).
constexpr GeneratedHeader generated[] = {
#include "solver_headers.inc"
};

constexpr const char* dash = " \u2014 ";  // "name — title"; the library files write " -- "

size_t title_separator(const std::string& first, size_t& length) {
  const size_t em = first.find(dash), ascii = first.find(" -- ");
  length = em < ascii ? std::string(dash).size() : 4;
  return std::min(em, ascii);
}

}  // namespace

std::vector<std::string> header_solver_names(const std::string& text) {
  const std::string first = text.substr(0, text.find('\n'));
  size_t length = 0;
  const size_t end = title_separator(first, length);
  if (end == std::string::npos) return {};
  std::vector<std::string> names;
  std::string name;
  for (char c : first.substr(0, end)) {
    if (c == ',' || c == ' ') {
      if (!name.empty()) names.push_back(name);
      name.clear();
    } else {
      name += c;
    }
  }
  if (!name.empty()) names.push_back(name);
  return names;
}

SourceHeader split_source_header(const std::string& file, const std::string& text) {
  SourceHeader h{file, text, "", "", ""};
  size_t line_end = text.find('\n');
  const std::string first = text.substr(0, line_end);
  size_t length = 0;
  const size_t sep = title_separator(first, length);
  h.title = sep == std::string::npos ? first : first.substr(sep + length);
  // Formula lines: indented by at least two spaces, straight after the title line.
  size_t at = line_end == std::string::npos ? text.size() : line_end + 1;
  while (at < text.size() && text.compare(at, 2, "  ") == 0) {
    const size_t end = text.find('\n', at);
    const size_t next = end == std::string::npos ? text.size() : end + 1;
    h.formula += text.substr(at, next - at);
    at = next;
  }
  h.notes = text.substr(at);
  return h;
}

std::optional<SourceHeader> solver_source_header(const std::string& solver) {
  for (const auto& g : generated) {
    const auto names = header_solver_names(g.text);
    if (std::find(names.begin(), names.end(), solver) != names.end())
      return split_source_header(g.file, g.text);
  }
  return std::nullopt;
}

}  // namespace solverlab
