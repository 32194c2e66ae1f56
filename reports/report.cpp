#include "reports/report.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "support/output_file.h"
#include "support/parallel.h"
#include "experiments/case_seconds.h"
#include "experiments/plan.h"
#include "experiments/suite.h"
#include "support/build_info.h"
#include "reports/figure_gnuplot.h"
#include "reports/gnuplot.h"
#include "reports/markup.h"
#include "reports/performance.h"
#include "reports/guide.h"
#include "reports/key_findings.h"
#include "reports/lab_link.h"
#include "reports/math_text.h"
#include "reports/pages.h"
#include "reports/solver_cards.h"
#include "reports/summary.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

namespace fs = std::filesystem;

namespace {

// Checks that the folders are one suite run or the complete shards of one, and returns
// which folder holds each case (manifest order).
std::vector<std::string> locate_cases(const std::vector<std::string>& dirs, Manifest& first) {
  std::vector<Manifest> manifests;
  for (const auto& d : dirs) manifests.push_back(read_manifest(d));
  first = manifests[0];
  std::map<int, std::string> shard_dir;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const Manifest& m = manifests[i];
    if (m.case_ids != first.case_ids || m.quick != first.quick || m.only != first.only ||
        m.shard_count != first.shard_count || m.plan != first.plan)
      throw UsageError("'" + dirs[i] + "' is not a shard of the same suite as '" + dirs[0] +
                       "' (different configuration or case list)");
    if (!shard_dir.emplace(m.shard_index, dirs[i]).second)
      throw UsageError("shard " + std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count) +
                       " is given twice ('" + shard_dir[m.shard_index] + "' and '" + dirs[i] + "')");
  }
  std::string missing;
  for (int s = 1; s <= first.shard_count; ++s)
    if (!shard_dir.count(s)) missing += (missing.empty() ? "" : ", ") + std::to_string(s);
  if (!missing.empty())
    throw UsageError("missing shard(s) " + missing + " of " + std::to_string(first.shard_count) +
                     "; give every shard's folder to --from");
  std::vector<std::string> where;
  for (size_t k = 0; k < first.case_ids.size(); ++k)
    where.push_back(shard_dir[int(k % size_t(first.shard_count)) + 1]);
  return where;
}

struct Drawn {
  const Experiment* experiment;
  std::vector<std::pair<Figure, DrawResult>> figures;
  std::vector<ReportTable> tables;
};

// Figures of one experiment that were drawn, by name.
using DrawnFigures = std::set<std::string>;

// A table cell: its text (reports/math_text.h) with a place to wrap after each '=', '/' and
// ';' ("error=3.26e-15;dt=0.01" is one word otherwise), so a table fits the page by wrapping
// between words and at these signs, never inside a word.
std::string cell_html(const std::string& text) {
  std::string marked;
  for (char c : text) {
    marked += c;
    if (c == '=' || c == '/' || c == ';') marked += '\x1f';
  }
  std::string r;
  for (char c : html_text(marked)) r += c == '\x1f' ? std::string("<wbr>") : std::string(1, c);
  return r;
}

void write_report_table(std::ostream& html, std::ostream& md, const ReportTable& t,
                        const std::string& experiment, const DrawnFigures& drawn) {
  const bool with_figures = !t.row_figures.empty();
  // A long table folds: its title is the <summary> a reader opens; any table sorts by a
  // click on a header (reports/pages.h).
  const bool fold = t.rows.size() > fold_rows;
  if (fold)
    html << "<details><summary><b>" << html_text(t.title) << "</b> (" << t.rows.size()
         << " rows: open to show, click a header to sort)</summary>\n";
  else
    html << "<h3>" << html_text(t.title) << "</h3>\n";
  if (!t.caption.empty()) html << "<p>" << html_text(t.caption) << "</p>\n";
  // The figure column comes second, beside the row's name, where a reader looks first.
  html << "<div class=\"table-wrap\"><table class=\"sortable\"><thead><tr>";
  for (size_t j = 0; j < t.header.size(); ++j) {
    html << "<th>" << html_text(t.header[j]) << "</th>";
    if (j == 0 && with_figures) html << "<th>figure</th>";
  }
  html << "</tr></thead><tbody>\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    html << "<tr>";
    for (size_t j = 0; j < t.rows[i].size(); ++j) {
      html << "<td>" << cell_html(t.rows[i][j]) << "</td>";
      if (j != 0 || !with_figures) continue;
      const std::string& f = t.row_figures.at(i);
      html << "<td>";
      if (drawn.count(f))
        html << "<a href=\"#" << html_escape(f) << "\"><img class=\"thumb\" src=\"" << experiment << "/"
             << html_escape(f) << ".png\" alt=\"" << html_escape(f) << "\"></a>";
      else
        html << (f.empty() ? "none" : "not drawn");
      html << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</tbody></table></div>\n" << (fold ? "</details>\n" : "");
  md << "### " << plain_text(t.title) << "\n\n";
  if (!t.caption.empty()) md << plain_text(t.caption) << "\n\n";
  md << "|";
  for (size_t j = 0; j < t.header.size(); ++j)
    md << " " << md_cell(plain_text(t.header[j])) << " |" << (j == 0 && with_figures ? " figure |" : "");
  md << "\n|";
  for (size_t j = 0; j < t.header.size() + with_figures; ++j) md << " --- |";
  md << "\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    md << "|";
    for (size_t j = 0; j < t.rows[i].size(); ++j) {
      md << " " << md_cell(plain_text(t.rows[i][j])) << " |";
      if (j != 0 || !with_figures) continue;
      const std::string& f = t.row_figures.at(i);
      md << " " << (drawn.count(f) ? "[" + f + "](" + experiment + "/" + f + ".png)" : f.empty() ? "none" : "not drawn")
         << " |";
    }
    md << "\n";
  }
  md << "\n";
}

// The command that regenerates one experiment's data (and so its figures) into a folder of
// its own beside the report's, with this suite's size.
std::string regenerate_command(const Manifest& m, const std::string& experiment, const std::string& out) {
  fs::path folder = fs::path(out).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();
  if (!m.plan.empty())  // a plan runs whole: its copy beside the report
    return "solverlab suite --plan " + shell_word((folder / m.plan).string()) + " --out " +
           shell_word(folder.string() + "-again");
  return std::string("solverlab suite") + (m.quick ? " --quick" : "") + " --only " + experiment + " --out " +
         shell_word(folder.string() + "-" + experiment);
}

// Tables wrap their words but never break one (a quote column broken mid-word reads badly);
// a table wider than the page scrolls inside its .table-wrap, the page itself never does.
const char* style = R"(body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1180px;margin:0 auto 2em;padding:0 1em;color:#222;line-height:1.45}
h1{margin:.4em 0 .2em}h2{border-bottom:2px solid #ccd;padding-bottom:.2em;margin-top:1.6em}
nav.bar{position:sticky;top:0;z-index:2;background:#f4f4fb;border-bottom:1px solid #ccd;padding:.35em .5em;font-size:.85em;line-height:1.7}
nav.bar a,nav.bar b{margin-right:.9em;white-space:nowrap}
table{border-collapse:collapse;margin:.6em 0 1.2em}td,th{border:1px solid #ccd;padding:.25em .6em;text-align:left;font-size:.92em;vertical-align:top}
th{background:#eef}table.sortable th{cursor:pointer}figure{margin:0;border:1px solid #dde;padding:.6em;background:#fcfcff}
figure img{max-width:100%;height:auto;display:block}figcaption{margin-top:.4em;font-size:.85em}
.figures{display:grid;grid-template-columns:repeat(auto-fill,minmax(520px,1fr));gap:1em;margin:1em 0}
.missing{color:#a00;font-weight:bold}.info td:first-child{font-weight:bold}
img.thumb{width:96px;height:auto}.table-wrap{overflow-x:auto;max-width:100%}.table-wrap td{overflow-wrap:normal;word-break:normal;hyphens:auto}
.table-wrap td:first-child{min-width:7em}details{margin:.6em 0}summary{cursor:pointer}
.findings{display:grid;grid-template-columns:repeat(4,1fr);gap:.7em}.finding{border:1px solid #dde;background:#fcfcff;padding:.4em;font-size:.8em;line-height:1.3}
.finding img{width:100%;height:auto;max-height:190px;object-fit:contain;display:block}
.finding.pair{grid-column:span 2}.finding .images{display:flex;gap:.3em}.finding .images a{flex:1}
.figures.many{grid-template-columns:repeat(auto-fill,minmax(360px,1fr))}figcaption details{margin:.2em 0 0}.finding h3{font-size:1.05em;margin:.2em 0}.finding p{margin:.2em 0}
dl.glossary dt{font-weight:bold;float:left;clear:left;width:13em}dl.glossary dd{margin:0 0 .3em 13.5em}
.math{font-family:'DejaVu Serif',serif}footer{margin-top:3em;border-top:2px solid #ccd;padding-top:.6em;font-size:.9em}
code{font-size:.9em}
)";

// The `solverlab report` command these options stand for.
std::string report_command(const ReportOptions& o) {
  std::string c = "solverlab report --from";
  for (const auto& f : o.from) c += " " + shell_word(f);
  if (!o.out.empty()) c += " --out " + shell_word(o.out);
  return c;
}


// A case file as the suite wrote it: as many data rows as its manifest records (a file
// cut at a line boundary, or only its header, is refused), and in every column that holds
// numbers, only finite numbers or NA (csv_number writes non-finite values as NA), so a
// cell edited to "hello" or "nan" is named with its line.
void check_case_data(const std::string& path, const CsvTable& t, long recorded_rows) {
  if (recorded_rows >= 0 && long(t.rows.size()) != recorded_rows)
    throw UsageError(path + ": " + std::to_string(t.rows.size()) + " data rows, but the suite wrote " +
                     std::to_string(recorded_rows) + " (suite.manifest): truncated or edited");
  for (size_t j = 0; j < t.header.size(); ++j) {
    bool numeric = false;
    for (const auto& row : t.rows)
      if (const auto x = parse_number(row[j]); x && std::isfinite(*x)) numeric = true;
    if (!numeric) continue;
    for (size_t i = 0; i < t.rows.size(); ++i) {
      const std::string& cell = t.rows[i][j];
      const auto x = parse_number(cell);
      if (cell != missing_value && !cell.empty() && !(x && std::isfinite(*x)))
        throw UsageError(path + ":" + std::to_string(i + 2) + ": column '" + t.header[j] + "' holds numbers, not '" +
                         cell + "' (a finite number or " + missing_value + ")");
    }
  }
}

// Draws every figure of `drawn`, `o.jobs` at a time (each is one or two gnuplot processes,
// independent of the others), then warns about those that failed, in report order
// (that gnuplot is missing, once).
void draw_all(const std::string& out, std::vector<Drawn>& drawn, const ReportOptions& o) {
  std::vector<std::pair<Drawn*, size_t>> figures;
  for (auto& d : drawn) {
    fs::create_directories(out + "/" + d.experiment->name);
    for (size_t i = 0; i < d.figures.size(); ++i) figures.push_back({&d, i});
  }
  if (o.progress) o.progress->stage("figures", long(figures.size()), double(figures.size()) * figure_seconds_estimate);
  run_in_parallel(figures.size(), o.jobs, [&](size_t k) {
    auto& [d, i] = figures[k];
    auto& [figure, result] = d->figures[i];
    result = draw_figure(out + "/" + d->experiment->name, figure);
    if (o.progress) o.progress->advance("drawing " + d->experiment->name + "/" + figure.name, figure_seconds_estimate);
  });
  bool warned_gnuplot = false;
  for (const auto& [d, i] : figures) {
    const auto& [figure, r] = d->figures[i];
    if (r.ok) continue;
    if (!gnuplot_available()) {
      if (!warned_gnuplot)
        std::cerr << "solverlab: warning: gnuplot not found on PATH: data and gnuplot "
                     "scripts are written, figures are not (install gnuplot-nox)\n";
      warned_gnuplot = true;
    } else {
      std::cerr << "solverlab: warning: figure " << d->experiment->name << "/" << figure.name
                << " not drawn: " << r.error << "\n";
    }
  }
}

// The footer of every page: what made the report, its version, the way back to the top. It
// links nowhere outside the report folder, so it reads the same wherever the folder is
// copied; the README is named, not linked.
std::string footer_html(const std::string& generated_by, const std::string& up) {
  return "<footer>Generated by <code>" + html_escape(generated_by) + "</code> (solverlab " +
         html_escape(solverlab_version()) + ") &middot; <a href=\"#top\">top</a> &middot; <a href=\"" + up +
         "index.html\">key findings</a> &middot; what every experiment measures: README.md and docs/ of "
         "solverlab's sources</footer>\n</body></html>\n";
}

// A caption cut after its first sentence when it is long (more than 240 characters): the
// sentence, and the rest ("" when not cut).
std::pair<std::string, std::string> first_sentence(const std::string& caption) {
  if (caption.size() <= 240) return {caption, ""};
  const size_t end = caption.find(". ", 20);
  if (end == std::string::npos || end > 240) return {caption, ""};
  return {caption.substr(0, end + 1), caption.substr(end + 2)};
}

// One figure of an experiment's page, in HTML and markdown.
// `lab_here`: the lab (lab.html, `solverlab lab --out DIR`) is in the report's folder, so a
// figure with its settings (Figure::lab) links there, replayed live.
void write_figure(std::ostream& html, std::ostream& md, const std::string& name, const Figure& f,
                  const DrawResult& r, const std::string& regenerate, bool lab_here) {
  const std::string base = name + "/" + f.name;
  html << "<figure id=\"" << html_escape(f.name) << "\">";
  if (r.ok && is_animation(f))  // the GIF itself, playing in the page
    html << "<a href=\"" << base << ".gif\"><img src=\"" << base << ".gif\" alt=\"" << html_escape(f.title)
         << " (animation)\"></a>";
  else if (r.ok)
    html << "<a href=\"" << base << ".svg\"><img src=\"" << base << ".png\" alt=\"" << html_escape(f.title)
         << "\"></a>";
  else
    html << "<p class=\"missing\">Figure not drawn: " << html_escape(r.error) << "</p>";
  // A long caption shows its first sentence; the rest opens on a click.
  const auto [first, rest] = first_sentence(f.caption);
  const std::string links = " (<a href=\"" + name + "/" + f.table + ".csv\">data</a>, <a href=\"" + base +
                            ".gp\">gnuplot script</a>; its data again: <code>" + html_escape(regenerate) + "</code>" +
                            (f.lab && lab_here ? "; <a class=\"lab-link\" href=\"" + html_escape(lab_href(*f.lab)) +
                                                     "\">open in the lab</a>"
                                               : std::string()) +
                            ")";
  html << "<figcaption><b>" << html_text(f.title) << ".</b> ";
  if (rest.empty())
    html << html_text(first) << links;
  else
    html << "<details><summary>" << html_text(first) << "</summary>" << html_text(rest) << links << "</details>";
  html << "</figcaption></figure>\n";
  if (r.ok && is_animation(f))
    md << "![" << plain_text(f.title) << "](" << base << ".gif)\n\n[Animation (GIF)](" << base << ".gif)\n\n";
  else if (r.ok)
    md << "![" << plain_text(f.title) << "](" << base << ".png)\n\n";
  else
    md << "**Figure not drawn:** " << r.error << "\n\n";
  md << "*" << plain_text(f.title) << ".* " << plain_text(f.caption) << " ([data](" << name << "/" << f.table
     << ".csv), [gnuplot script](" << base << ".gp); its data again: `" << regenerate << "`)\n\n";
}

// What the report is of, said first: the suite (quick or full, every experiment or some) or
// a plan (its file and cases), never a plan called "full size".
std::vector<std::pair<std::string, std::string>> run_info(const Manifest& m) {
  auto items = build_info(m.quick, m.only).items;
  if (!m.plan.empty())
    for (auto& [label, value] : items)
      if (label == "suite") {
        label = "plan";
        value = "a plan, not the suite: " + m.plan + ", " + std::to_string(m.case_ids.size()) + " cases";
      }
  return items;
}

// The index (key findings, how to read, contents, this run), the summary and guide pages,
// one page per experiment, the solver cards' list; report.md holds all of it in one file.
void write_pages(const std::string& out, const ReportOptions& o, const Manifest& manifest, const Tables& tables,
                 const std::vector<Drawn>& drawn) {
  const std::string generated_by = o.command.empty() ? report_command(o) : o.command;
  const auto summary = summary_tables(tables);
  const auto guide = guide_tables(tables);
  std::vector<PageLink> pages = {{"index.html", "Key findings"}};
  if (!summary.empty()) pages.push_back({"summary.html", "Summary"});
  if (!guide.empty()) pages.push_back({"which-solver.html", "Which solver"});
  for (const auto& d : drawn) pages.push_back({d.experiment->name + ".html", d.experiment->name});
  pages.push_back({"solvers.html", "Solver cards"});
  if (std::filesystem::exists(out + "/lab.html")) pages.push_back({"lab.html", "The lab"});
  std::set<std::string> drawn_figures;
  for (const auto& d : drawn)
    for (const auto& [f, r] : d.figures) {
      if (r.ok) drawn_figures.insert(f.name);
    }
  const bool plan = !manifest.plan.empty();
  const bool lab_here = std::filesystem::exists(out + "/lab.html");
  const std::string title = plan ? "solverlab report of a plan" : "solverlab report";

  OutputFile md_file(out + "/report.md");
  std::ostream& md = md_file.stream();
  md << "# " << title << "\n\nThe particle-systems course's integrators, written by hand, against "
        "Boost.Odeint and GSL on the course's scenes: error, energy, stability and cost.\n\n";

  // --- index.html: what this run shows, how to read it, where everything is.
  OutputFile index_file(out + "/index.html");
  std::ostream& index = index_file.stream();
  index << page_start(title, style, nav_bar(pages, "index.html", "")) << "<h1 id=\"top\">" << title
        << "</h1>\n<p>The particle-systems course's integrators, written by hand, against Boost.Odeint and GSL "
           "on the course's scenes: error, energy, stability and cost."
        << (plan ? " This report is of a plan (" + html_escape(manifest.plan) + "), not of the suite." : "")
        << "</p>\n";
  std::vector<Headline> headlines;
  for (auto& h : key_findings(tables)) {
    std::vector<std::string> shown;
    for (const auto& f : h.figures)
      if (drawn_figures.count(f)) shown.push_back(f);
    if (shown.empty() && !h.figures.empty()) continue;  // its figure was not drawn (--only, a plan)
    if (std::none_of(pages.begin(), pages.end(), [&](const PageLink& p) { return p.file == h.experiment + ".html"; }))
      continue;  // its experiment did not run
    h.figures = shown;
    headlines.push_back(std::move(h));
  }
  if (!headlines.empty()) {
    index << "<h2 id=\"findings\">What this run shows</h2>\n<div class=\"findings\">\n";
    md << "## What this run shows\n\n";
    for (const auto& h : headlines) {
      const std::string page = h.experiment + ".html";
      const std::string anchor = h.figures.empty() ? "" : "#" + h.figures.front();
      index << "<div class=\"finding" << (h.figures.size() > 1 ? " pair" : "") << "\"><h3><a href=\""
            << html_escape(page + anchor) << "\">" << html_text(h.title) << "</a></h3><div class=\"images\">";
      for (const auto& f : h.figures)
        index << "<a href=\"" << html_escape(page + "#" + f) << "\"><img src=\"" << html_escape(h.experiment + "/" + f)
              << ".png\" alt=\"" << html_escape(f) << "\"></a>";
      index << "</div><p>" << html_text(h.sentence) << "</p></div>\n";  // its $t^{2}$ as t²
      md << "- **" << h.title << "** (" << h.experiment << "): " << plain_text(h.sentence)
         << "\n";
    }
    index << "</div>\n";
    md << "\n";
  }
  index << "<h2 id=\"how-to-read\">How to read this</h2>\n<p>Each experiment has a page of its own (the bar at the "
           "top); a figure's caption says what it plots and what its data show, its numbers computed from the "
           "CSV beside it. The terms the tables use:</p>\n<dl class=\"glossary\">\n";
  index << "<p>" << (lab_here ? "<a href=\"lab.html\">The lab</a> (lab.html, beside this report) replays a "
                                 "trajectory figure's settings live in the browser (its \"open in the lab\" link)."
                               : "The lab replays a trajectory figure's settings live in the browser: write it "
                                 "beside this report with <code>solverlab lab --out " + html_escape(out) +
                                     "</code>, then rebuild the pages (<code>solverlab report --from " +
                                     html_escape(out) + "</code>) for the figures' links.")
        << "</p>\n";
  md << "## How to read this\n\n";
  for (const auto& [term, meaning] : glossary()) {
    index << "<dt>" << html_escape(term) << "</dt><dd>" << html_escape(meaning) << "</dd>\n";
    md << "- **" << term << "**: " << meaning << "\n";
  }
  index << "</dl>\n<h2 id=\"contents\">Contents</h2>\n<ul>\n";
  md << "\n";
  for (size_t i = 1; i < pages.size(); ++i) {
    std::string what;
    for (const auto& d : drawn)
      if (d.experiment->name + ".html" == pages[i].file) what = ": " + d.experiment->title;
    index << "<li><a href=\"" << pages[i].file << "\">" << html_escape(pages[i].label) << "</a>" << html_text(what)
          << "</li>\n";
  }
  index << "</ul>\n<details><summary><b>This run</b>: version, build, machine</summary>\n<table class=\"info\">\n";
  md << "| | |\n| --- | --- |\n";
  for (const auto& [label, value] : run_info(manifest)) {
    index << "<tr><td>" << html_escape(label) << "</td><td>" << html_escape(value) << "</td></tr>\n";
    md << "| " << label << " | " << md_cell(value) << " |\n";
  }
  index << "</table></details>\n" << footer_html(generated_by, "");
  md << "\n";

  // --- summary.html and which-solver.html
  if (!summary.empty()) {
    OutputFile f(out + "/summary.html");
    f.stream() << page_start("Summary - " + title, style, nav_bar(pages, "summary.html", ""))
               << "<h1 id=\"top\">Summary</h1>\n";
    md << "## Summary\n\n";
    for (const auto& t : summary) write_report_table(f.stream(), md, t, "", {});
    f.stream() << footer_html(generated_by, "");
    f.commit();
  }
  if (!guide.empty()) {
    OutputFile f(out + "/which-solver.html");
    const std::string how = guide_decision_paragraph(tables);
    f.stream() << page_start("Which solver - " + title, style, nav_bar(pages, "which-solver.html", ""))
               << "<h1 id=\"top\">Which solver for which scene</h1>\n<p>" << html_text(how) << "</p>\n";
    md << "## Which solver for which scene\n\n" << plain_text(how) << "\n\n";
    for (const auto& t : guide) write_report_table(f.stream(), md, t, "", {});
    f.stream() << footer_html(generated_by, "");
    f.commit();
  }

  // --- one page per experiment
  for (const auto& d : drawn) {
    const std::string& name = d.experiment->name;
    DrawnFigures drawn_here;
    for (const auto& [f, r] : d.figures)
      if (r.ok) drawn_here.insert(f.name);
    const std::string regenerate = regenerate_command(manifest, name, out);
    OutputFile page(out + "/" + name + ".html");
    std::ostream& html = page.stream();
    html << page_start(d.experiment->title + " - " + title, style, nav_bar(pages, name + ".html", ""))
         << "<h1 id=\"top\">" << html_text(d.experiment->title) << "</h1>\n<p>" << html_text(d.experiment->summary)
         << "</p>\n";
    md << "## " << plain_text(d.experiment->title) << "\n\n" << plain_text(d.experiment->summary) << "\n\n";
    // Tables first when they decide rows by a figure (the claims): the figures they point to follow.
    // Many figures: three to a row rather than two, so the page stays within its screens.
    if (!d.figures.empty()) html << "<div class=\"figures" << (d.figures.size() > 12 ? " many" : "") << "\">\n";
    for (const auto& [f, r] : d.figures) write_figure(html, md, name, f, r, regenerate, lab_here);
    if (!d.figures.empty()) html << "</div>\n";
    for (const auto& t : d.tables) write_report_table(html, md, t, name, drawn_here);
    html << footer_html(generated_by, "");
    page.commit();
  }

  // --- the solver cards: solvers.html lists them, solvers/NAME.html each
  std::vector<CardFigure> card_figures;
  for (const auto& d : drawn)
    for (const auto& [f, r] : d.figures) card_figures.push_back({d.experiment->name, f, r.ok});
  OutputFile cards(out + "/solvers.html");
  cards.stream() << page_start("Solver cards - " + title, style, nav_bar(pages, "solvers.html", ""))
                 << "<h1 id=\"top\">Solver cards</h1>\n";
  write_solver_cards(out, tables, card_figures, style, cards.stream(), md, nav_bar(pages, "", "../"));
  cards.stream() << footer_html(generated_by, "");
  cards.commit();

  md << "---\n\nGenerated by `" << generated_by << "` (solverlab " << solverlab_version()
     << ") · [top](#" << (plan ? "solverlab-report-of-a-plan" : "solverlab-report")
     << ") · what every experiment measures: README.md and docs/ of solverlab's sources\n";
  index_file.commit();
  md_file.commit();
}

}  // namespace

static int build_report_in(const ReportOptions& o, const std::string& out);

int build_report(const ReportOptions& o) {
  if (o.from.empty()) throw UsageError("report: --from DIR [DIR...] is required");
  const std::string out = o.out.empty() ? o.from[0] : o.out;
  std::error_code ec;
  const bool made = !fs::exists(out, ec);
  try {
    return build_report_in(o, out);
  } catch (const UsageError&) {
    // A refused report leaves nothing behind: not even the folder it made for itself.
    if (made && fs::is_directory(out, ec) && fs::is_empty(out, ec)) fs::remove(out, ec);
    throw;
  }
}

static int build_report_in(const ReportOptions& o, const std::string& out) {
  Manifest manifest;
  const std::vector<std::string> where = locate_cases(o.from, manifest);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || ::access(out.c_str(), W_OK) != 0)
    throw UsageError("report: cannot write to '" + out + "'");
  // The row count each folder's manifest records for case k (-1: not recorded).
  std::map<std::string, Manifest> manifests;
  auto case_rows = [&](const std::string& dir, size_t k) -> long {
    if (!manifests.count(dir)) manifests[dir] = read_manifest(dir);
    const auto& rows = manifests[dir].case_rows;
    return k < rows.size() ? rows[k] : -1;
  };

  // The case list of this binary must be the manifest's: same experiments, same cases.
  SuiteConfig config;
  config.quick = manifest.quick;
  // A plan run's experiments come from the plan copied beside its manifest.
  std::vector<Experiment> planned;
  if (!manifest.plan.empty()) planned = plan_experiments(read_plan(o.from[0] + "/" + manifest.plan));
  const auto listed = list_cases(config, manifest.only, manifest.plan.empty() ? experiment_registry() : planned);
  if (listed.size() != manifest.case_ids.size())
    throw UsageError("report: '" + o.from[0] + "' was written by a different case list (" +
                     std::to_string(manifest.case_ids.size()) + " cases, this solverlab lists " +
                     std::to_string(listed.size()) + ")");

  // Read every case file first: a truncated or malformed one stops the report here.
  Tables tables;
  for (size_t k = 0; k < listed.size(); ++k) {
    const Case& c = listed[k].item;
    if (c.id != manifest.case_ids[k])
      throw UsageError("report: case " + std::to_string(k) + " is '" + manifest.case_ids[k] +
                       "' in the manifest but '" + c.id + "' here (different case list)");
    const std::string path = where[k] + "/" + case_path(c.id);
    if (!fs::exists(path))
      throw UsageError("report: missing case file '" + path + "' (the suite did not finish)");
    CsvTable part = read_csv(path);
    if (part.header != c.header)
      throw UsageError(path + ":1: header differs from the one case '" + c.id + "' writes");
    check_case_data(path, part, case_rows(where[k], k));
    CsvTable& table = tables[c.table];
    table.name = c.table;
    table.header = c.header;
    for (auto& row : part.rows) table.rows.push_back(std::move(row));
  }

  // Tables, figures, report tables: per experiment, in registry order.
  std::vector<Drawn> drawn;
  std::set<std::string> seen;
  for (const auto& lc : listed) {
    const Experiment* e = lc.experiment;
    if (!seen.insert(e->name).second) continue;
    const std::string dir = out + "/" + e->name;
    fs::create_directories(dir);
    Tables mine;
    for (const auto& other : listed)
      if (other.experiment == e) mine[other.item.table] = tables[other.item.table];
    for (const auto& [name, table] : mine) {
      OutputFile f(dir + "/" + name + ".csv");
      f.stream() << csv_line(table.header) << "\n";
      for (const auto& row : table.rows) f.stream() << csv_line(row) << "\n";
      f.commit();
    }
    Drawn d{e, {}, e->report_tables ? e->report_tables(mine) : std::vector<ReportTable>{}};
    for (auto& figure : e->figures(mine)) d.figures.push_back({std::move(figure), DrawResult{}});
    drawn.push_back(std::move(d));
  }
  // --- performance hook: when DIR/performance/benchmarks.csv (scripts/bench.sh's
  // Google Benchmark CSV) exists, a Performance section with its tidy table and figures.
  static const Experiment performance_section = [] {
    Experiment e;
    e.name = "performance";
    e.title = "Performance: time per step against Boost.Odeint and GSL";
    e.summary =
        "solverlab_bench (scripts/bench.sh; docs/performance.md): CPU time per step of each "
        "hand-written solver and its library counterparts on the benchmarks' scene, with the f-evaluations "
        "alone and the memory-bandwidth bound of a STREAM-like triad on this machine.";
    return e;
  }();
  if (const auto bench = performance_table(o.from[0] + "/performance/benchmarks.csv")) {
    const std::string dir = out + "/performance";
    fs::create_directories(dir);
    OutputFile f(dir + "/" + bench->name + ".csv");
    f.stream() << csv_line(bench->header) << "\n";
    for (const auto& row : bench->rows) f.stream() << csv_line(row) << "\n";
    f.commit();
    Drawn d{&performance_section, {}, {}};
    for (auto& figure : performance_figures(*bench)) d.figures.push_back({std::move(figure), DrawResult{}});
    drawn.push_back(std::move(d));
  }
  // --- end of performance hook
  draw_all(out, drawn, o);  // every figure, the performance section's too

  write_pages(out, o, manifest, tables, drawn);
  bool missing_figures = false;
  for (const auto& d : drawn)
    for (const auto& [f, r] : d.figures) missing_figures = missing_figures || !r.ok;
  return missing_figures ? exit_figures_missing : 0;
}

const char* report_style() { return style; }

}  // namespace solverlab
