#include "reports/solver_cards.h"

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "experiments/metrics/stability_functions.h"
#include "experiments/metrics/stability_theory.h"
#include "reports/figure_gnuplot.h"
#include "reports/guide.h"
#include "reports/markup.h"
#include "reports/math_text.h"
#include "reports/summary.h"
#include "solvers/registry.h"
#include "solvers/source_headers.h"
#include "support/format.h"
#include "support/output_file.h"

namespace solverlab {

namespace fs = std::filesystem;

namespace {

// The stability-regions experiment's grid of one solver (experiments/stability_regions_experiment.cpp,
// grid_table): columns re, im, stable.
const std::string regions_prefix = "stability-regions-";

// The names of the tables a figure reads: its own, and every table whose CSV file its
// script names ('NAME.csv', "NAME.csv" or .../NAME.csv).
// Every panel of a described figure: its still panels and those of every frame.
std::vector<const Panel*> panels_of(const Figure& figure) {
  std::vector<const Panel*> all;
  for (const auto& p : figure.panels) all.push_back(&p);
  for (const auto& frame : figure.frames)
    for (const auto& p : frame) all.push_back(&p);
  return all;
}

// The tables a described figure's series and colour maps read ("" is the figure's own).
std::vector<std::string> described_tables(const Figure& figure) {
  std::vector<std::string> read = {figure.table};
  auto add = [&](const std::string& name) {
    const std::string t = name.empty() ? figure.table : name;
    if (std::find(read.begin(), read.end(), t) == read.end()) read.push_back(t);
  };
  for (const Panel* p : panels_of(figure)) {
    for (const auto& s : p->series)
      if (!s.x.empty()) add(s.table);
    if (p->colour_map) add(p->colour_map->table);
  }
  return read;
}

std::vector<std::string> tables_read(const Figure& figure, const Tables& tables) {
  std::vector<std::string> read;
  for (const auto& name : described_tables(figure))
    if (tables.count(name)) read.push_back(name);
  return read;
}

// The registered solver a table without a "solver" column belongs to: the longest
// registered name S with the table's name ending in "-S"; "" for none.
std::string table_owner(const std::string& table) {
  std::string owner;
  for (const auto& e : solver_registry()) {
    const std::string suffix = "-" + e.name;
    if (table.size() > suffix.size() && table.compare(table.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        e.name.size() > owner.size())
      owner = e.name;
  }
  return owner;
}

// Where the grid's stable points reach from z = 0 along one axis (`along` is "re" going
// negative, or "im" going positive, with the other coordinate 0): the last grid point up to
// which every point is stable; ">= x" when that is the grid's edge.
std::string measured_extent(const CsvTable& grid, bool real_axis) {
  std::map<double, bool> line;  // distance from 0 -> stable
  for (const auto& r : grid.records()) {
    const double re = r.number("re"), im = r.number("im");
    const double across = real_axis ? im : re, along = real_axis ? -re : im;
    if (std::abs(across) < 1e-9 && along > -1e-9) line[along] = r.text("stable") == "1";
  }
  if (line.empty()) return "-";
  double reach = 0, spacing = 0, previous = line.begin()->first;  // spacing: the smallest step
  for (const auto& point : line) {
    const double step = point.first - previous;
    if (step > 1e-9 && (spacing == 0 || step < spacing)) spacing = step;
    previous = point.first;
  }
  bool to_edge = true;
  for (const auto& [distance, stable] : line) {
    if (!stable) {
      to_edge = false;
      break;
    }
    reach = distance;
  }
  return (to_edge ? ">= " : "") + format_significant(reach, 3) +
         (spacing > 0 ? " (grid step " + format_significant(spacing, 3) + ")" : "");
}

std::string theory_extent(const RationalFunction& r, Complex direction) {
  const double x = ray_extent(r, direction);
  return std::isinf(x) ? "unbounded" : format_significant(x, 3);
}

std::string figure_href(const CardFigure& f, const std::string& up) {
  return up + f.experiment + "/" + f.figure.name + (is_animation(f.figure) ? ".gif" : ".png");
}

}  // namespace

// Whether a described figure draws the solver: a panel titled by it, a curve with its look,
// or a curve of the rows whose solver column names it.
bool description_names_solver(const Figure& figure, const std::string& solver) {
  auto is = [&](const std::string& spec) { return spec == solver || spec.rfind(solver + ":", 0) == 0; };
  for (const Panel* p : panels_of(figure)) {
    if (is(p->title)) return true;  // a panel per solver (the trajectory grids)
    for (const auto& s : p->series) {
      if (s.look.kind == LookKind::solver && is(s.look.solver)) return true;
      for (const auto& w : s.where)
        if (w.column == "solver" && !w.negated && is(w.equals)) return true;
    }
  }
  return false;
}

bool figure_shows_solver(const Figure& figure, const std::string& solver, const Tables& tables) {
  if (description_names_solver(figure, solver))
    return true;
  for (const auto& name : tables_read(figure, tables))
    if (tables.at(name).column("solver") < 0 && table_owner(name) == solver) return true;
  return false;
}

SolverCard solver_card(const SolverEntry& entry, const Tables& tables, const std::vector<CardFigure>& figures) {
  SolverCard c;
  c.name = entry.name;
  c.summary = entry.summary;
  c.family = entry.family;
  c.properties = property_words(entry.properties);
  const auto solver = make_solver(entry.name);
  c.order = std::to_string(solver->order());
  const auto f_evals = solver->f_evals_per_step();
  c.cost = f_evals ? std::to_string(*f_evals) : "varies (Newton iterations or adaptive steps)";
  if (const auto h = solver_source_header(entry.name)) {
    c.source_file = h->file;
    c.formula = h->formula;
    // A header without formula lines (a library file, in prose): the whole of it, first line
    // included, since that line's sentence runs on.
    c.title = h->formula.empty() ? "" : h->title;
    c.notes = h->formula.empty() ? h->text : h->notes;
  }

  // Per scene, in the tables' order: convergence-*, energy-*, stability-* (the summary's).
  std::vector<std::string> scenes;
  std::map<std::string, CardScene> by_scene;
  auto scene_of = [&](const std::string& scene) -> CardScene& {
    if (!by_scene.count(scene)) {
      scenes.push_back(scene);
      by_scene[scene].scene = scene;
    }
    return by_scene[scene];
  };
  for (const auto& [name, t] : tables) {
    const bool convergence = name.starts_with("convergence-"), energy = name.starts_with("energy-");
    const bool stability = name.starts_with("stability-") && !name.starts_with(regions_prefix);
    if (!(convergence || energy || stability) || t.column("scene") < 0 || t.column("solver") < 0) continue;
    for (const auto& row : t.records()) {
      CardScene& s = scene_of(row.text("scene"));
      std::string& cell = convergence ? s.observed_order : energy ? s.energy_class : s.stability_limit;
      if (cell == "-") cell = "not run";  // the experiment ran this scene
      if (row.text("solver") != entry.name) continue;
      if (convergence) {
        cell = report_order(row.text("fitted_order")) + (row.text("order_flag") == "1" ? " (!)" : "");
      } else if (energy) {  // its class is on the run's last row; n/a until there is one
        if (row.text("last") == "1") cell = row.text("energy_class").empty() ? "n/a" : row.text("energy_class");
        else if (cell == "not run") cell = "n/a";
      } else {
        cell = stability_limit_text(row);
        const std::string theory = row.text("theory_omega_max_dt");
        if (!theory.empty() && theory != missing_value)
          cell += " (theory " + report_number(theory) + ", " + row.text("theory_source") + ")";
      }
    }
  }
  // The guide's searches: its answer per target on each scene.
  for (const auto& [name, t] : tables) {
    if (!name.starts_with(guide_table_prefix) || t.column("solver") < 0) continue;
    for (const auto& row : t.records()) {
      CardScene& s = scene_of(row.text("scene"));
      if (s.cheapest == "-") s.cheapest = "not run";
      if (row.text("solver") != entry.name) continue;
      const bool energy = row.text("metric") == "max_rel_energy_error";
      std::string answer = (energy ? "energy <= " : "error <= ") + report_number(row.text("target")) + ": ";
      if (!row.text("pruned").empty()) {
        answer += "pruned";
      } else if (row.text("met") == "1") {
        answer += row.text("f_evals") + " f, " + report_number(row.text("wall_seconds_median")) + " s";
      } else {
        answer += "missed (closest " + report_number(row.text("error")) + ")";
        c.avoid_for.push_back(std::string(energy ? "energy" : "error") + " <= " + report_number(row.text("target")) +
                              " on " + row.text("scene") + ": not reached within the search's budget (closest " +
                              report_number(row.text("error")) + ")");
      }
      s.cheapest = s.cheapest == "not run" ? answer : s.cheapest + "; " + answer;
    }
  }
  for (const auto& s : scenes) c.scenes.push_back(by_scene[s]);
  for (const auto& s : c.scenes) {
    if (s.energy_class == "BOUNDED") c.use_for.push_back("long runs on " + s.scene + ": energy BOUNDED");
    if (s.energy_class == "GAIN" || s.energy_class == "LOSS" || s.energy_class == "FAILED")
      c.avoid_for.push_back("long runs on " + s.scene + ": energy " + s.energy_class);
    if (s.stability_limit == "no interval")
      c.avoid_for.push_back("oscillatory motion like " + s.scene + "'s at any step: no stability interval");
    else if (s.stability_limit != "-" && s.stability_limit != "not run" && s.stability_limit.rfind(">=", 0) != 0 &&
             s.stability_limit != "numerical failure")
      c.avoid_for.push_back("steps with omega_max dt above " + s.stability_limit.substr(0, s.stability_limit.find(' ')) +
                            " on " + s.scene + " (measured stability limit)");
  }
  for (const auto& g : guide_choices(tables)) {
    if (!g.pick) continue;
    const bool won = g.pick->solver == entry.name;
    const bool tied = std::find(g.ties.begin(), g.ties.end(), entry.name) != g.ties.end();
    if (won || tied)
      c.use_for.push_back(g.target.text() + " on " + g.scene + " (" + g.horizon + "): " +
                          (won ? (g.ties.empty() ? "fastest measured" : "fastest measured, in a tie")
                               : "tied with " + g.pick->solver));
  }

  if (auto it = tables.find(regions_prefix + entry.name); it != tables.end()) {
    c.extents.measured = true;
    c.extents.real = measured_extent(it->second, true);
    c.extents.imaginary = measured_extent(it->second, false);
  }
  if (const auto r = known_stability_function(entry.name)) {
    c.extents.theory_real = theory_extent(*r, Complex(-1, 0));
    c.extents.theory_imaginary = theory_extent(*r, Complex(0, 1));
  }
  // Every figure that shows it; among them, its stability-region figure: the one that reads its grid.
  for (const auto& f : figures) {
    if (!figure_shows_solver(f.figure, entry.name, tables)) continue;
    c.figures.push_back(f);
    for (const auto& name : tables_read(f.figure, tables))
      if (name == regions_prefix + entry.name) {
        c.regions.push_back(f);
        break;
      }
  }
  return c;
}

namespace {

std::vector<std::pair<std::string, std::string>> facts(const SolverCard& c) {
  return {{"summary", c.summary},
          {"family", c.family},
          {"properties", c.properties},
          {"order", c.order + " (Solver::order(), default options)"},
          {"f-evaluations per step", c.cost + " (Solver::f_evals_per_step())"},
          {"source", c.source_file.empty() ? "no source header (registered at run time)" : c.source_file}};
}

}  // namespace

std::string card_html(const SolverCard& c, const std::string& style, const StandaloneCard* standalone,
                      const std::string& nav) {
  const std::string up = standalone ? "" : "../";  // from the page to the figures' folders
  std::ostringstream h;
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << html_escape(c.name)
    << " - solverlab solver card</title><style>" << style
    << "pre{background:#f6f6fb;border:1px solid #dde;padding:.6em;overflow-x:auto;font-size:.9em}"
       "img.region{width:560px;max-width:100%;height:auto}</style></head><body>\n"
    << (standalone ? "" : !nav.empty() ? nav : "<p><a href=\"../solvers.html\">&larr; report</a></p>\n") << "<h1 id=\"top\">"
    << html_escape(c.name)
    << "</h1>\n<p>" << html_text(c.title.empty() ? c.summary : c.title) << "</p>\n<table class=\"info\">\n";
  for (const auto& [k, v] : facts(c)) h << "<tr><td>" << k << "</td><td>" << html_escape(v) << "</td></tr>\n";
  h << "</table>\n";
  for (const auto& [title, lines] : {std::pair{"Use it for", &c.use_for}, std::pair{"Avoid it for", &c.avoid_for}}) {
    h << "<h2>" << title << "</h2>\n";
    if (lines->empty()) h << "<p>Nothing measured in this run says so.</p>\n";
    else h << "<ul>\n";
    for (const auto& line : *lines) h << "<li>" << html_text(line) << "</li>\n";
    if (!lines->empty()) h << "</ul>\n";
  }
  h << "<h2>Formula</h2>\n";
  if (!c.formula.empty())
    h << "<pre class=\"formula\">" << html_text(c.formula) << "</pre>\n";
  else
    h << "<p>The header writes no formula lines; its description:</p>\n";
  if (!c.notes.empty())
    h << "<p>From <code>" << html_escape(c.source_file) << "</code>:</p>\n<pre class=\"notes\">"
      << html_text(c.notes) << "</pre>\n";
  h << "<h2>Stability region</h2>\n<table><tr><th></th><th>measured (grid)</th><th>theory (declared R(z))</th></tr>\n"
    << "<tr><td>negative real axis</td><td>" << html_escape(c.extents.real) << "</td><td>"
    << html_escape(c.extents.theory_real) << "</td></tr>\n<tr><td>imaginary axis</td><td>"
    << html_escape(c.extents.imaginary) << "</td><td>" << html_escape(c.extents.theory_imaginary)
    << "</td></tr>\n</table>\n";
  if (!c.extents.measured)
    h << "<p>No stability-regions grid for it in this run (the experiment maps one-step, fixed-step "
         "solvers of first-order problems, when it runs).</p>\n";
  if (c.regions.empty()) h << "<p>Stability-region figure: none.</p>\n";
  for (const auto& f : c.regions)
    h << "<figure><a href=\"" << html_escape(figure_href(f, up)) << "\"><img class=\"region\" src=\""
      << html_escape(figure_href(f, up)) << "\" alt=\"" << html_escape(f.figure.title) << "\"></a><figcaption>"
      << html_escape(f.figure.title) << " (its panel " << html_escape(c.name) << ")</figcaption></figure>\n";
  h << "<h2>On every scene</h2>\n<div class=\"table-wrap\"><table><thead><tr><th>scene</th><th>observed order</th>"
       "<th>energy class</th><th>largest stable omega dt</th><th>cheapest to the guide's targets</th></tr></thead><tbody>\n";
  for (const auto& s : c.scenes)
    h << "<tr><td>" << html_escape(s.scene) << "</td><td>" << html_escape(s.observed_order) << "</td><td>"
      << html_escape(s.energy_class) << "</td><td>" << html_escape(s.stability_limit) << "</td><td>"
      << html_escape(s.cheapest) << "</td></tr>\n";
  h << "</tbody></table></div>\n<p>'-': the experiment did not run the scene; 'not run': it ran the scene "
       "without this solver; (!): the observed order differs from the declared one.</p>\n<h2>Figures</h2>\n";
  if (c.figures.empty()) h << "<p>None.</p>\n";
  else h << "<ul>\n";
  for (const auto& f : c.figures)
    h << "<li><a href=\"" << html_escape(standalone ? figure_href(f, up) : "../" + f.experiment + ".html#" + f.figure.name) << "\">"
      << html_escape(f.figure.title)
      << "</a> (" << html_escape(f.experiment) << (f.drawn ? "" : ", not drawn") << ")</li>\n";
  if (!c.figures.empty()) h << "</ul>\n";
  if (standalone) h << standalone->html_sections;
  h << "</body></html>\n";
  return h.str();
}

std::string card_markdown(const SolverCard& c, const StandaloneCard* standalone) {
  std::ostringstream m;
  m << "### " << c.name << "\n\n" << (c.title.empty() ? c.summary : c.title) << " ([card](" << (standalone ? "" : "solvers/")
    << c.name << ".html))\n\n| | |\n| --- | --- |\n";
  for (const auto& [k, v] : facts(c)) m << "| " << k << " | " << md_cell(v) << " |\n";
  m << "\n";
  for (const auto& [title, lines] : {std::pair{"Use it for", &c.use_for}, std::pair{"Avoid it for", &c.avoid_for}}) {
    m << title << ":" << (lines->empty() ? " nothing measured in this run says so." : "") << "\n\n";
    for (const auto& line : *lines) m << "- " << md_cell(line) << "\n";
    if (!lines->empty()) m << "\n";
  }
  if (!c.formula.empty()) m << "```\n" << c.formula << "```\n\n";
  if (!c.notes.empty()) m << "From `" << c.source_file << "`:\n\n```\n" << c.notes << "```\n\n";
  m << "| stability extent | measured | theory |\n| --- | --- | --- |\n| negative real axis | " << c.extents.real
    << " | " << c.extents.theory_real << " |\n| imaginary axis | " << c.extents.imaginary << " | "
    << c.extents.theory_imaginary << " |\n\n";
  if (c.regions.empty()) m << "Stability-region figure: none.\n\n";
  for (const auto& f : c.regions) m << "Stability-region figure: [" << f.figure.title << "](" << figure_href(f, "") << ")\n\n";
  m << "| scene | observed order | energy class | largest stable omega dt | cheapest to the guide's targets |\n"
       "| --- | --- | --- | --- | --- |\n";
  for (const auto& s : c.scenes)
    m << "| " << md_cell(s.scene) << " | " << md_cell(s.observed_order) << " | " << md_cell(s.energy_class) << " | "
      << md_cell(s.stability_limit) << " | " << md_cell(s.cheapest) << " |\n";
  m << "\nFigures:";
  if (c.figures.empty()) m << " none.";
  m << "\n\n";
  for (const auto& f : c.figures) m << "- [" << f.figure.title << "](" << figure_href(f, "") << ")\n";
  m << "\n";
  if (standalone) m << standalone->markdown_sections;
  return m.str();
}

void write_solver_cards(const std::string& out, const Tables& tables, const std::vector<CardFigure>& figures,
                        const std::string& style, std::ostream& index_html, std::ostream& report_md,
                        const std::string& nav) {
  fs::create_directories(out + "/solvers");
  index_html << "<p id=\"solver-cards\">One page per registered solver: its formula, "
                "order and cost from its source, its stability region, its results on every scene and "
                "the figures it appears in.</p>\n<ul>\n";
  report_md << "## Solver cards\n\nOne card per registered solver (also as solvers/NAME.html): its formula, "
               "order and cost from its source, its stability region, its results on every scene and the "
               "figures it appears in. '-': the experiment did not run the scene; 'not run': it ran the scene "
               "without this solver; (!): the observed order differs from the declared one.\n\n";
  for (const auto& entry : solver_registry()) {
    const SolverCard card = solver_card(entry, tables, figures);
    OutputFile page(out + "/solvers/" + entry.name + ".html");
    page.stream() << card_html(card, style, nullptr, nav);
    page.commit();
    index_html << "<li><a href=\"solvers/" << html_escape(entry.name) << ".html\">" << html_escape(entry.name)
               << "</a>: " << html_escape(entry.summary) << "</li>\n";
    report_md << card_markdown(card);
  }
  index_html << "</ul>\n";
}

}  // namespace solverlab
