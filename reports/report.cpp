#include "reports/report.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "support/output_file.h"
#include "support/parallel.h"
#include "experiments/plan.h"
#include "experiments/suite.h"
#include "support/build_info.h"
#include "reports/figure_gnuplot.h"
#include "reports/gnuplot.h"
#include "reports/markup.h"
#include "reports/performance.h"
#include "reports/guide.h"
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

void write_report_table(std::ostream& html, std::ostream& md, const ReportTable& t,
                        const std::string& experiment, const DrawnFigures& drawn) {
  const bool with_figures = !t.row_figures.empty();
  html << "<h3>" << html_escape(t.title) << "</h3>\n";
  if (!t.caption.empty()) html << "<p>" << html_escape(t.caption) << "</p>\n";
  // The figure column comes second, beside the row's name, where a reader looks first.
  html << "<div class=\"table-wrap\"><table><thead><tr>";
  for (size_t j = 0; j < t.header.size(); ++j) {
    html << "<th>" << html_escape(t.header[j]) << "</th>";
    if (j == 0 && with_figures) html << "<th>figure</th>";
  }
  html << "</tr></thead><tbody>\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    html << "<tr>";
    for (size_t j = 0; j < t.rows[i].size(); ++j) {
      html << "<td>" << html_escape(t.rows[i][j]) << "</td>";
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
  html << "</tbody></table></div>\n";
  md << "### " << t.title << "\n\n";
  if (!t.caption.empty()) md << t.caption << "\n\n";
  md << "|";
  for (size_t j = 0; j < t.header.size(); ++j)
    md << " " << md_cell(t.header[j]) << " |" << (j == 0 && with_figures ? " figure |" : "");
  md << "\n|";
  for (size_t j = 0; j < t.header.size() + with_figures; ++j) md << " --- |";
  md << "\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    md << "|";
    for (size_t j = 0; j < t.rows[i].size(); ++j) {
      md << " " << md_cell(t.rows[i][j]) << " |";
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

const char* style = R"(body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1180px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{margin-bottom:.2em}h2{border-bottom:2px solid #ccd;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:.6em 0 1.2em}td,th{border:1px solid #ccd;padding:.25em .6em;text-align:left;font-size:.92em}
th{background:#eef}figure{margin:1.2em 0;border:1px solid #dde;padding:.6em;background:#fcfcff}
figure img{max-width:100%;height:auto;display:block}figcaption{margin-top:.4em;font-size:.95em}
.missing{color:#a00;font-weight:bold}nav a{margin-right:1em}.info td:first-child{font-weight:bold}
img.thumb{width:160px;height:auto}.table-wrap{overflow-x:auto}.table-wrap table{width:100%}.table-wrap td{overflow-wrap:anywhere}.table-wrap td:first-child{overflow-wrap:normal;min-width:7em}footer{margin-top:3em;border-top:2px solid #ccd;padding-top:.6em;font-size:.9em}
code{font-size:.9em}
)";

// The `solverlab report` command these options stand for.
std::string report_command(const ReportOptions& o) {
  std::string c = "solverlab report --from";
  for (const auto& f : o.from) c += " " + shell_word(f);
  if (!o.out.empty()) c += " --out " + shell_word(o.out);
  return c;
}

// The README beside the sources this binary was built from, relative to the report's
// folder; "" when it is not there (an installed binary without its sources).
std::string readme_link(const std::string& out) {
  const fs::path readme = fs::path(solverlab_source_dir()) / "README.md";
  std::error_code ec;
  if (!fs::exists(readme, ec)) return "";
  const fs::path relative = fs::relative(readme, out, ec);
  return ec || relative.empty() ? "" : relative.string();
}

// What one figure costs, roughly, in the seconds the suite's cases are weighed in on the
// progress line (experiments/case_seconds.h): 35 s of gnuplot for the full suite's 110
// figures, PNG and SVG, with --jobs 1 (this project's 2-core machine, 2026-12-22).
constexpr double figure_seconds = 0.3;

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
  if (o.progress) o.progress->add_total(long(figures.size()), double(figures.size()) * figure_seconds);
  run_in_parallel(figures.size(), o.jobs, [&](size_t k) {
    auto& [d, i] = figures[k];
    auto& [figure, result] = d->figures[i];
    result = draw_figure(out + "/" + d->experiment->name, figure);
    if (o.progress) o.progress->advance("drawing " + d->experiment->name + "/" + figure.name, figure_seconds);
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
  // --- performance hook (issue 7): when DIR/performance/benchmarks.csv (scripts/bench.sh's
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

  // index.html and report.md, the same content.
  OutputFile html_file(out + "/index.html"), md_file(out + "/report.md");
  std::ostream& html = html_file.stream();
  std::ostream& md = md_file.stream();
  const BuildInfo info = build_info(manifest.quick, manifest.only);
  html << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       << "<title>solverlab report</title><style>" << style << "</style></head><body>\n"
       << "<h1 id=\"top\">solverlab report</h1>\n<p>The particle-systems course's integrators, written by hand, "
          "against Boost.Odeint and GSL on the course's scenes: error, energy, stability and cost.</p>\n"
       << "<table class=\"info\">\n";
  md << "# solverlab report\n\nThe particle-systems course's integrators, written by hand, against "
        "Boost.Odeint and GSL on the course's scenes: error, energy, stability and cost.\n\n"
        "| | |\n| --- | --- |\n";
  for (const auto& [label, value] : info.items) {
    html << "<tr><td>" << html_escape(label) << "</td><td>" << html_escape(value) << "</td></tr>\n";
    md << "| " << label << " | " << md_cell(value) << " |\n";
  }
  const auto guide = guide_tables(tables);
  html << "</table>\n<nav><a href=\"#summary\">Summary</a>" << (guide.empty() ? "" : "<a href=\"#guide\">Which solver</a>");
  for (const auto& d : drawn) html << "<a href=\"#" << d.experiment->name << "\">" << html_escape(d.experiment->title) << "</a>";
  html << "<a href=\"#solver-cards\">Solver cards</a>";
  html << "</nav>\n<h2 id=\"summary\">Summary</h2>\n";
  md << "\n## Summary\n\n";
  for (const auto& t : summary_tables(tables)) write_report_table(html, md, t, "", {});
  if (!guide.empty()) {
    html << "<h2 id=\"guide\">Which solver for which scene</h2>\n";
    md << "## Which solver for which scene\n\n";
    const std::string how = guide_decision_paragraph(tables);
    html << "<p>" << html_escape(how) << "</p>\n";
    md << how << "\n\n";
  }
  for (const auto& t : guide) write_report_table(html, md, t, "", {});
  for (const auto& d : drawn) {
    const std::string& name = d.experiment->name;
    DrawnFigures drawn_here;
    for (const auto& [f, r] : d.figures)
      if (r.ok) drawn_here.insert(f.name);
    const std::string regenerate = regenerate_command(manifest, name, out);
    html << "<h2 id=\"" << name << "\">" << html_escape(d.experiment->title) << "</h2>\n<p>"
         << html_escape(d.experiment->summary) << "</p>\n";
    md << "## " << d.experiment->title << "\n\n" << d.experiment->summary << "\n\n";
    for (const auto& [f, r] : d.figures) {
      const std::string base = name + "/" + f.name;
      html << "<figure id=\"" << html_escape(f.name) << "\">";
      if (r.ok && is_animation(f))  // the GIF itself, playing in the page
        html << "<a href=\"" << base << ".gif\"><img src=\"" << base << ".gif\" alt=\""
             << html_escape(f.title) << " (animation)\"></a>";
      else if (r.ok)
        html << "<a href=\"" << base << ".svg\"><img src=\"" << base << ".png\" alt=\""
             << html_escape(f.title) << "\"></a>";
      else
        html << "<p class=\"missing\">Figure not drawn: " << html_escape(r.error) << "</p>";
      html << "<figcaption><b>" << html_escape(f.title) << ".</b> " << html_escape(f.caption)
           << " (<a href=\"" << name << "/" << f.table << ".csv\">data</a>, <a href=\"" << base
           << ".gp\">gnuplot script</a>; its data again: <code>" << html_escape(regenerate)
           << "</code>)</figcaption></figure>\n";
      if (r.ok && is_animation(f))
        md << "![" << f.title << "](" << base << ".gif)\n\n[Animation (GIF)](" << base << ".gif)\n\n";
      else if (r.ok)
        md << "![" << f.title << "](" << base << ".png)\n\n";
      else
        md << "**Figure not drawn:** " << r.error << "\n\n";
      md << "*" << f.title << ".* " << f.caption << " ([data](" << name << "/" << f.table
         << ".csv), [gnuplot script](" << base << ".gp); its data again: `" << regenerate << "`)\n\n";
    }
    for (const auto& t : d.tables) write_report_table(html, md, t, name, drawn_here);
  }
  std::vector<CardFigure> card_figures;
  for (const auto& d : drawn)
    for (const auto& [f, r] : d.figures) card_figures.push_back({d.experiment->name, f, r.ok});
  write_solver_cards(out, tables, card_figures, style, html, md);
  // Footer: how this report was made, and the way back.
  const std::string generated_by = o.command.empty() ? report_command(o) : o.command;
  const std::string readme = readme_link(out);
  html << "<footer>Generated by <code>" << html_escape(generated_by) << "</code> (solverlab "
       << html_escape(solverlab_version()) << ") &middot; <a href=\"#top\">top</a>";
  if (!readme.empty()) html << " &middot; <a href=\"" << html_escape(readme) << "\">README</a>";
  html << "</footer>\n</body></html>\n";
  md << "---\n\nGenerated by `" << generated_by << "` (solverlab " << solverlab_version() << ") · [top](#solverlab-report)";
  if (!readme.empty()) md << " · [README](" << readme << ")";
  md << "\n";
  html_file.commit();
  md_file.commit();
  bool missing_figures = false;
  for (const auto& d : drawn)
    for (const auto& [f, r] : d.figures) missing_figures = missing_figures || !r.ok;
  return missing_figures ? exit_figures_missing : 0;
}

const char* report_style() { return style; }

}  // namespace solverlab
