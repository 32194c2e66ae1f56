// The report's HTML pages (reports/report.cpp, reports/solver_cards.cpp): each starts with
// the same navigation bar and style, so a reader moves between the key findings, the
// summary, one page per experiment, the claims and the solver cards without scrolling a
// single long page. Long tables fold into <details> and sort by a click on their header
// (a few lines of script, no framework; without script they are plain tables).
#pragma once

#include <string>
#include <vector>

namespace solverlab {

struct PageLink {
  std::string file;   // relative to the report folder, e.g. "energy.html"
  std::string label;  // what the bar shows
};

// The bar: every page, the current one marked; `up` is the way from the page's folder to
// the report folder ("" or "../").
std::string nav_bar(const std::vector<PageLink>& pages, const std::string& current, const std::string& up);

// "<!doctype html>…<body>" with the style, the sorting script and the bar.
std::string page_start(const std::string& title, const std::string& style, const std::string& nav);

// Rows above which a table is folded (a <details> the reader opens) rather than shown.
inline constexpr size_t fold_rows = 12;

// The small script that sorts a table.sortable by the column whose header is clicked
// (numbers as numbers, the rest as text; a second click reverses).
const char* sort_script();

}  // namespace solverlab
