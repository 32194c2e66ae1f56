#include "reports/check_card.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "experiments/metrics/check_card_tables.h"
#include "experiments/metrics/stability_functions.h"
#include "experiments/metrics/stability_theory.h"
#include "reports/figure_gnuplot.h"
#include "reports/gnuplot.h"
#include "reports/markup.h"
#include "reports/report.h"
#include "reports/solver_cards.h"
#include "solvers/registry.h"
#include "support/csv.h"
#include "support/format.h"
#include "support/output_file.h"

namespace solverlab {

namespace {

std::string base_name(const std::string& spec) { return spec.substr(0, spec.find(':')); }
// The figure and its data go where the report puts them, DIR/EXPERIMENT/.
const std::string figure_folder = "stability-regions";

std::string region_figure_name(const std::string& spec) { return check_card_stem(spec) + "-region"; }

void write_csv(const std::string& dir, const CsvTable& t) {
  OutputFile file(dir + "/" + t.name + ".csv");
  file.stream() << csv_line(t.header) << "\n";
  for (const auto& row : t.rows) file.stream() << csv_line(row) << "\n";
  file.commit();
}

// The card's "On every scene" cells check has no measurement for: "-" (no experiment ran
// the scene) and "not run" mean a suite's experiments, which check is not.
void mark_unmeasured(SolverCard& card) {
  for (auto& s : card.scenes)
    for (std::string* cell : {&s.observed_order, &s.energy_class, &s.stability_limit})
      if (*cell == "-" || *cell == "not run") *cell = "not measured by check";
}

std::string check_sections_html(const SolverCheck& check, const std::string& region_sentence,
                                const std::string& figure_error) {
  std::ostringstream h;
  h << "<h2>What check measured</h2>\n<p>" << html_escape("solverlab check " + check.solver + (check.quick ? " --quick" : ""))
    << ": " << (check.passed() ? "every declared property holds" : "a declared property FAILS") << ".</p>\n";
  if (!region_sentence.empty()) h << "<p class=\"region-agreement\">" << html_escape(region_sentence) << "</p>\n";
  if (!figure_error.empty()) h << "<p class=\"missing\">Region figure not drawn: " << html_escape(figure_error) << "</p>\n";
  h << "<div class=\"table-wrap\"><table><thead><tr><th>status</th><th>check</th><th>measured</th><th>expected</th>"
       "<th>how</th></tr></thead><tbody>\n";
  for (const auto& i : check.items)
    h << "<tr><td>" << status_name(i.status) << "</td><td>" << html_escape(i.name) << "</td><td>"
      << html_escape(i.measured_text) << "</td><td>" << html_escape(i.expected_text) << "</td><td>"
      << html_escape(i.detail) << "</td></tr>\n";
  h << "</tbody></table></div>\n";
  if (!check.behaves_like.empty()) {
    h << "<h2>It behaves like</h2>\n<ul>\n";
    for (const auto& b : check.behaves_like) h << "<li>" << html_escape(b) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<p>Not measured by check: the suite's comparisons (which solver is cheapest for an error, its results "
       "on the other scenes); run <code>solverlab suite</code> for those.</p>\n";
  return h.str();
}

std::string check_sections_markdown(const SolverCheck& check, const std::string& region_sentence,
                                    const std::string& figure_error) {
  std::ostringstream m;
  m << "#### What check measured\n\n`solverlab check " << check.solver << (check.quick ? " --quick" : "") << "`: "
    << (check.passed() ? "every declared property holds" : "a declared property FAILS") << ".\n\n";
  if (!region_sentence.empty()) m << region_sentence << "\n\n";
  if (!figure_error.empty()) m << "Region figure not drawn: " << figure_error << "\n\n";
  m << "| status | check | measured | expected | how |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& i : check.items)
    m << "| " << status_name(i.status) << " | " << md_cell(i.name) << " | " << md_cell(i.measured_text) << " | "
      << md_cell(i.expected_text) << " | " << md_cell(i.detail) << " |\n";
  m << "\n";
  if (!check.behaves_like.empty()) {
    m << "It behaves like:\n\n";
    for (const auto& b : check.behaves_like) m << "- " << b << "\n";
    m << "\n";
  }
  m << "Not measured by check: the suite's comparisons (which solver is cheapest for an error, its results on the "
       "other scenes); run `solverlab suite` for those.\n\n";
  return m.str();
}

}  // namespace

std::string check_card_stem(const std::string& spec) {
  std::string stem = spec;
  std::replace_if(stem.begin(), stem.end(), [](char c) { return c == ':' || c == ',' || c == '='; }, '-');
  return stem;
}

std::vector<std::string> check_card_paths(const std::string& dir, const std::string& spec) {
  const std::string stem = dir + "/" + check_card_stem(spec);
  std::vector<std::string> paths = {stem + ".html", stem + ".md"};
  if (maps_stability_region(spec))
    for (const std::string& file : {region_figure_name(spec) + ".gp", region_figure_name(spec) + ".png",
                                    region_figure_name(spec) + ".svg", stability_map_table(spec) + ".csv",
                                    declared_boundary_table + ".csv"})
      paths.push_back(dir + "/" + figure_folder + "/" + file);
  return paths;
}

RegionAgreement region_agreement(const CsvTable& grid) {
  RegionAgreement a;
  for (const auto& r : grid.records()) {
    const std::string declared = r.text("analytic_stable"), measured = r.text("stable");
    ++a.points;
    if (declared == missing_value) continue;
    a.declared = true;
    a.stable_not_declared += measured == "1" && declared == "0";
    a.declared_not_stable += measured == "0" && declared == "1";
  }
  return a;
}

std::string region_agreement_sentence(const RegionAgreement& a) {
  const std::string of = " of the " + std::to_string(a.points) + " grid points";
  if (!a.declared) return "No R(z) is declared: the region drawn from the code alone, with no boundary to hold it to.";
  if (a.mismatches() == 0)
    return "The region drawn from the code and the declared boundary |R(z)| = 1 agree at every one" + of + ".";
  return "The region drawn from the code DISAGREES with the declared boundary |R(z)| = 1 at " +
         std::to_string(a.mismatches()) + of + " (" + std::to_string(a.stable_not_declared) +
         " stable though the declared R(z) is not, " + std::to_string(a.declared_not_stable) +
         " unstable though it is): the code is not the method its R(z) declares.";
}

CheckCardResult write_check_card(const std::string& dir, const SolverCheck& check, const Tables& tables) {
  const std::string stem = check_card_stem(check.solver);
  CheckCardResult result;
  std::vector<CardFigure> figures;
  std::string sentence;
  if (auto grid = tables.find(stability_map_table(check.solver)); grid != tables.end()) {
    sentence = region_agreement_sentence(region_agreement(grid->second));
    const std::string folder = dir + "/" + figure_folder;
    std::filesystem::create_directories(folder);
    write_csv(folder, grid->second);
    write_csv(folder, tables.at(declared_boundary_table));
    // The experiment's figure, which draws one panel per grid in the tables.
    for (const auto& experiment : experiment_registry()) {
      if (experiment.name != "stability-regions") continue;
      for (Figure f : experiment.figures(tables)) {
        f.name = region_figure_name(check.solver);
        // One panel: narrower than the experiment's 1100 pixels (set for three columns).
        f.width = 640;
        f.columns = 1;
        const DrawResult drawn = draw_figure(folder, f);
        result.figure_error = drawn.error;
        if (drawn.ok) result.region_png = folder + "/" + f.name + ".png";
        figures.push_back({figure_folder, f, drawn.ok});
      }
    }
  }
  SolverCard card = solver_card(find_solver(base_name(check.solver)), tables, figures);
  card.name = stem;
  // The declared R(z) of the spec checked, whose options may differ from the defaults the card
  // was built for.
  const auto declared = known_stability_function(check.solver);
  const auto extent = [&](Complex direction) {
    const double x = ray_extent(*declared, direction);
    return std::isinf(x) ? std::string("unbounded") : format_significant(x, 3);
  };
  card.extents.theory_real = declared ? extent(Complex(-1, 0)) : "-";
  card.extents.theory_imaginary = declared ? extent(Complex(0, 1)) : "-";
  mark_unmeasured(card);
  if (!card.extents.measured)
    sentence = "No region drawn: one step on dahlquist is R(z) only for a one-step, fixed-step solver of first-order "
               "problems.";
  const StandaloneCard own{check_sections_html(check, sentence, result.figure_error),
                           check_sections_markdown(check, sentence, result.figure_error)};
  result.html = dir + "/" + stem + ".html";
  result.markdown = dir + "/" + stem + ".md";
  OutputFile html(result.html), markdown(result.markdown);
  html.stream() << card_html(card, report_style(), &own);
  markdown.stream() << card_markdown(card, &own);
  html.commit();
  markdown.commit();
  return result;
}

}  // namespace solverlab
