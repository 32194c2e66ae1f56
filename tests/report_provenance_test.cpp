// The report's claims table shows what the notes say, what was
// tested and how it was decided, with numbers a person can read (3 significant digits,
// each one the CSV's number rounded), and each claim's figure beside its row; every figure
// says the command that makes its data again (and that command does); the footer says
// what made the report and links back to the top and to the README; the info table says
// which experiments ran. Read from suites run as a user runs them (relative --out).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "reports/math_text.h"
#include "experiments/experiment.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;
using testing::read_file;

const testing::SuiteOutput& claims_suite() {
  static const auto r = testing::cached_suite("claims", "--quick --only claims");
  return r;
}

// The cells of one markdown table row ("| a | b \| c |" -> {"a", "b | c"}).
std::vector<std::string> markdown_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cell.substr(1, cell.size() - 2));  // the spaces around a cell
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

// The rows (header first) of the markdown table under the heading `title`.
std::vector<std::vector<std::string>> markdown_table(const std::string& md, const std::string& title) {
  std::vector<std::vector<std::string>> rows;
  size_t at = md.find("### " + title + "\n");
  if (at == std::string::npos) return rows;
  at = md.find("\n|", at);
  while (at != std::string::npos && at + 1 < md.size() && md[at + 1] == '|') {
    const size_t end = md.find('\n', at + 1);
    const std::string line = md.substr(at + 1, end - at - 1);
    if (line.rfind("| ---", 0) != 0) rows.push_back(markdown_cells(line));
    at = end;
  }
  return rows;
}

// Decimal numbers written in `text` with more significant digits than `digits` (a scan of
// its own, so that it does not share a bug with the code that rounds them).
std::vector<std::string> long_numbers(const std::string& text, int digits) {
  std::vector<std::string> found;
  for (size_t i = 0; i < text.size();) {
    if (!std::isdigit(static_cast<unsigned char>(text[i])) ||
        (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.'))) {
      ++i;
      continue;
    }
    size_t j = i;  // digits, then at most one '.' followed by digits ("0.001..0.01" is two numbers)
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    if (j + 1 < text.size() && text[j] == '.' && std::isdigit(static_cast<unsigned char>(text[j + 1])))
      for (++j; j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]));) ++j;
    const std::string mantissa = text.substr(i, j - i);
    int significant = 0;
    bool leading = true;
    for (char c : mantissa) {
      if (c == '.') continue;
      if (leading && c == '0') continue;
      leading = false;
      ++significant;
    }
    if (mantissa.find('.') != std::string::npos && significant > digits) found.push_back(mantissa);
    i = j;
  }
  return found;
}

// "name=1.5; other name=2" -> the numbers after each entry's last '='.
std::vector<double> evidence_values(const std::string& evidence) {
  std::vector<double> values;
  size_t start = 0;
  while (start < evidence.size()) {
    size_t end = evidence.find("; ", start);
    if (end == std::string::npos) end = evidence.size();
    const std::string entry = evidence.substr(start, end - start);
    values.push_back(std::stod(entry.substr(entry.rfind('=') + 1)));
    start = end + 2;
  }
  return values;
}

TEST(SuiteReport, ClaimsTableShowsTheClaimItsVerdictsAndEvidenceTo3DigitsWithItsFigure) {
  const auto& s = claims_suite();
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto rows = markdown_table(read_file(s.dir + "/report.md"), "The course's claims");
  ASSERT_GT(rows.size(), 1u);
  const std::vector<std::string> header = rows[0];
  const std::vector<std::string> expected_header = {"claim", "figure", "slide and quote",
                                                    "scope and statement tested",
                                                    "verdict on the slide: expected, observed", "beyond the slide",
                                                    "a teacher can say", "evidence"};
  EXPECT_EQ(header, expected_header);
  const CsvTable csv = read_csv(s.dir + "/claims/claims.csv");
  const CsvTable evidence = read_csv(s.dir + "/claims/claims-evidence.csv");
  ASSERT_EQ(rows.size() - 1, csv.rows.size());
  for (size_t k = 1; k < rows.size(); ++k) {
    const auto& row = rows[k];
    ASSERT_EQ(row.size(), expected_header.size()) << row[0];
    const CsvRecord c = csv.record(csv.rows[k - 1]);
    const std::string id = c.text("id");
    EXPECT_EQ(row[0], id);
    for (const auto& cell : row) EXPECT_EQ(long_numbers(cell, 3), std::vector<std::string>{}) << id << ": " << cell;
    // The notes' words, their TeX formulas as plain text (reports/math_text.h).
    EXPECT_NE(row[2].find(plain_text(c.text("quote"))), std::string::npos) << id << ": the notes' words";
    EXPECT_NE(row[2].find(c.text("slide")), std::string::npos) << id;
    EXPECT_NE(row[4].find("expected " + c.text("expected")), std::string::npos) << id << ": " << row[4];
    EXPECT_NE(row[4].find("observed " + c.text("observed")), std::string::npos) << id << ": " << row[4];
    EXPECT_EQ(row[4].find("MISMATCH") != std::string::npos, c.text("as_expected") == "0") << id;
    EXPECT_NE(row[3].find(c.text("scope")), std::string::npos) << id << ": the scope";
    EXPECT_FALSE(c.text("teacher_sentence").empty()) << id;
    // Each number of the evidence is the CSV's, to 3 significant digits.
    if (!c.text("evidence").empty()) {
      const auto shown = evidence_values(row[7]), measured = evidence_values(c.text("evidence"));
      ASSERT_EQ(shown.size(), measured.size()) << id;
      for (size_t i = 0; i < shown.size(); ++i)
        EXPECT_NEAR(shown[i], measured[i], 5e-3 * std::abs(measured[i])) << id << " evidence " << i;
    }
    bool has_figure = false;
    for (const auto& e : evidence.rows) has_figure = has_figure || evidence.record(e).text("id") == id;
    const std::string link = "[claim-" + id + "](claims/claim-" + id + ".png)";
    EXPECT_EQ(row[1], has_figure ? link : "none") << id;
    if (has_figure) {
      EXPECT_TRUE(fs::exists(s.dir + "/claims/claim-" + id + ".png")) << id;
    }
    // A claim this run cannot decide says how to decide it.
    if (c.text("observed") == "NOT DECIDED") {
      EXPECT_NE(row[4].find("--bench-results"), std::string::npos) << id << ": " << row[4];
    }
  }
}

// The verdict words follow the data: a claim whose observed verdict is not the expected one
// reads MISMATCH (the suite's claims all match, so this is the case where the cell flips).
TEST(ReportTables, ClaimsTableSaysMismatchWhenTheObservedVerdictIsNotTheExpectedOne) {
  CsvTable claims;
  claims.name = "claims";
  claims.header = {"id", "slide", "quote", "scope", "statement", "expected", "condition", "observed",
                   "as_expected", "detail", "beyond", "teacher_sentence", "evidence", "erratum"};
  claims.rows = {{"a", "S", "Q", "sc", "st", "CONFIRMED", "", "REFUTED", "0", "d", "", "t", "x=1.23456", "fix a"},
                 {"b", "S", "Q", "sc", "st", "CONFIRMED", "", "CONFIRMED", "1", "d", "f: REFUTED (e)", "t",
                  "x=0.000123456", "fix b"}};
  const auto tables = find_experiment("claims").report_tables({{"claims", claims}});
  ASSERT_EQ(tables.size(), 2u);
  // The errata follow the verdicts: "a" is refuted and listed, "b" has a correction but
  // was confirmed, so it is not.
  ASSERT_EQ(tables[1].rows.size(), 1u);
  EXPECT_EQ(tables[1].rows[0][0], "a");
  EXPECT_EQ(tables[1].rows[0][3], "fix a");
  ASSERT_EQ(tables[0].rows.size(), 2u);
  EXPECT_NE(tables[0].rows[0][3].find("observed REFUTED: MISMATCH"), std::string::npos) << tables[0].rows[0][3];
  EXPECT_NE(tables[0].rows[1][3].find("observed CONFIRMED, as expected"), std::string::npos);
  EXPECT_EQ(tables[0].rows[0][4], "none");  // no finding beyond the slide
  EXPECT_EQ(tables[0].rows[1][4], "f: REFUTED (e)");
  EXPECT_EQ(tables[0].rows[0].back(), "x=1.23");
  EXPECT_EQ(tables[0].rows[1].back(), "x=0.000123");
  EXPECT_EQ(tables[0].row_figures, (std::vector<std::string>{"", ""}));  // no evidence table: no figure
}

// Every claim figure's caption says each curve's smallest and largest value, and they are
// its data's (recomputed here from claims-evidence.csv), so no caption can call a flat
// curve rising without the numbers beside it.
TEST(SuiteReport, ClaimCaptionsGiveEachCurvesRangeFromItsData) {
  const auto& s = claims_suite();
  const std::string md = read_file(s.dir + "/report.md");
  const CsvTable evidence = read_csv(s.dir + "/claims/claims-evidence.csv");
  std::map<std::pair<std::string, std::string>, std::pair<double, double>> range;
  for (const auto& r : evidence.records()) {
    if (r.text("y") == "NA") continue;
    const double y = std::stod(r.text("y"));
    auto [it, fresh] = range.emplace(std::pair{r.text("id"), r.text("series")}, std::pair{y, y});
    it->second = {std::min(it->second.first, y), std::max(it->second.second, y)};
  }
  ASSERT_FALSE(range.empty());
  for (const auto& [key, lo_hi] : range) {
    const auto& [id, series] = key;
    const size_t caption = md.find("*Claim " + id + ":");
    ASSERT_NE(caption, std::string::npos) << id;
    const std::string line = md.substr(caption, md.find('\n', caption) - caption);
    const size_t from = line.find("Per curve, the smallest and largest value: ");
    ASSERT_NE(from, std::string::npos) << id << ": " << line;
    size_t at = line.find(": " + series + " ", from);  // the first entry, or a later one
    if (at == std::string::npos || at != from + std::string("Per curve, the smallest and largest value").size())
      at = line.find("; " + series + " ", from);
    ASSERT_NE(at, std::string::npos) << id << " " << series << ": " << line;
    at += 2;
    double lo = 0, hi = 0;
    ASSERT_EQ(std::sscanf(line.c_str() + at + series.size(), " %lf to %lf", &lo, &hi), 2) << line.substr(at, 80);
    EXPECT_NEAR(lo, lo_hi.first, 0.05 * std::abs(lo_hi.first) + 1e-300) << id << " " << series;
    EXPECT_NEAR(hi, lo_hi.second, 0.05 * std::abs(lo_hi.second) + 1e-300) << id << " " << series;
  }
}

// The report's errata are exactly the claims this run refuted that carry a correction.
TEST(SuiteReport, ErrataListEveryRefutedClaimWithItsCorrection) {
  const auto& s = claims_suite();
  const auto rows = markdown_table(read_file(s.dir + "/report.md"), "Errata: slides found wrong");
  ASSERT_FALSE(rows.empty());
  std::vector<std::string> listed, refuted;
  for (size_t k = 1; k < rows.size(); ++k) listed.push_back(rows[k][0]);
  const CsvTable csv = read_csv(s.dir + "/claims/claims.csv");
  for (const auto& r : csv.records())
    if (r.text("observed") == "REFUTED" && !r.text("erratum").empty()) refuted.push_back(r.text("id"));
  EXPECT_EQ(listed, refuted);
  for (const char* id : {"backwind-summary-sign", "verlet-velocity-estimate"})
    EXPECT_NE(std::find(listed.begin(), listed.end(), id), listed.end()) << id;
}

// Every figure of the quick suite names the command that makes its data again, with the
// suite's size and the figure's own experiment.
TEST(SuiteReport, EveryFigureSaysTheCommandThatMakesItsDataAgain) {
  const auto s = testing::cached_suite("quick", "--quick");
  const std::string html = testing::report_html(s.dir);
  int figures = 0;
  for (size_t at = html.find("<figure"); at != std::string::npos; at = html.find("<figure", at + 1)) {
    const std::string figure = html.substr(at, html.find("</figure>", at) - at);
    const size_t src = figure.find("src=\"") + 5;
    const std::string experiment = figure.substr(src, figure.find('/', src) - src);
    EXPECT_NE(figure.find("its data again: <code>solverlab suite --quick --only " + experiment +
                          " --out quick-" + experiment + "</code>"),
              std::string::npos)
        << figure.substr(0, 300);
    ++figures;
  }
  EXPECT_GT(figures, 10);
}

// ... and that command does: run as written, from the folder the suite ran in, it writes
// the same data tables.
TEST(SuiteReport, TheFigureCommandMakesTheSameData) {
  const auto& s = claims_suite();
  const std::string md = read_file(s.dir + "/report.md");
  const std::string key = "its data again: `";
  const size_t at = md.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::string command = md.substr(at + key.size(), md.find('`', at + key.size()) - at - key.size());
  ASSERT_EQ(command.rfind("solverlab ", 0), 0u) << command;
  const std::string cwd = fs::path(s.dir).parent_path().string();
  fs::remove_all(cwd + "/claims-claims");
  const auto again = testing::run_cli_in(cwd, command.substr(std::string("solverlab ").size()));
  ASSERT_EQ(again.exit_code, 0) << command << "\n" << again.err;
  const auto tables = testing::data_tables(s.dir), tables_again = testing::data_tables(cwd + "/claims-claims");
  EXPECT_FALSE(tables.empty());
  EXPECT_EQ(tables, tables_again) << command;
}

// The footer of every page says what made the report and links to the top and to the key
// findings, never outside the report folder: the README is named, so a report copied to
// another machine has no dead link (SuiteQuick.EveryLinkAndImageOfEveryPageResolves checks
// the links of every page).
TEST(SuiteReport, FooterSaysWhatMadeItAndLinksToTheTopAndTheFindings) {
  const auto& s = claims_suite();
  const std::string md = read_file(s.dir + "/report.md");
  const std::string command = "solverlab suite --quick --only claims --out claims";
  EXPECT_NE(md.find("Generated by `" + command + "`"), std::string::npos);
  EXPECT_EQ(md.find("](../"), std::string::npos) << "report.md links outside its folder";
  for (const auto& page : testing::report_pages(s.dir)) {
    SCOPED_TRACE(page);
    const std::string html = read_file(s.dir + "/" + page);
    if (page.find('/') != std::string::npos) continue;  // a card: its own page (solver_cards_test)
    EXPECT_NE(html.find("<footer>Generated by <code>" + command + "</code>"), std::string::npos);
    EXPECT_NE(html.find("id=\"top\""), std::string::npos);
    EXPECT_NE(html.find("<a href=\"#top\">top</a>"), std::string::npos);
    EXPECT_NE(html.find("<a href=\"index.html\">key findings</a>"), std::string::npos);
    EXPECT_NE(html.find("README.md"), std::string::npos);
    EXPECT_EQ(html.find("href=\"../"), std::string::npos) << "a link outside the report folder";
  }
}

// The info table: which experiments ran, and the flags with one space between them.
TEST(SuiteReport, InfoTableSaysWhichExperimentsRan) {
  const std::string only = read_file(claims_suite().dir + "/report.md");
  EXPECT_NE(only.find("| suite | quick (--quick: the CI size), only claims |"), std::string::npos);
  const std::string all = read_file(testing::cached_suite("quick", "--quick").dir + "/report.md");
  EXPECT_NE(all.find("| suite | quick (--quick: the CI size), every experiment |"), std::string::npos);
  const size_t build = all.find("| build | ");
  ASSERT_NE(build, std::string::npos);
  const std::string line = all.substr(build, all.find('\n', build) - build);
  EXPECT_EQ(line.find("  "), std::string::npos) << line;
}

}  // namespace
}  // namespace solverlab
