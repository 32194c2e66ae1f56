// claims — the course's claims (experiments/claims/), each decided by the same code as
// `solverlab claims`: one case per claim, its verdict row in the table "claims" and the
// data that decided it in "claims-evidence" (claim, series, x, y); a figure per claim
// with data; the claims table in the report. Thresholds: each claim file's header.
// The claims have no size knob: they are already CI-sized (all together ~6 s), so
// --quick runs them unchanged. The timing claim is NOT DECIDED here (no benchmark file).
#include <algorithm>
#include <cmath>

#include "experiments/case_helpers.h"
#include "experiments/claims/claims_report.h"
#include "experiments/curve_facts.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

const CsvRow claim_header = {"id", "slide", "quote", "scope", "statement", "expected", "condition",
                             "observed", "as_expected", "detail", "beyond", "teacher_sentence", "evidence",
                             "erratum"};
const CsvRow evidence_header = {"id", "series", "x", "y"};

std::vector<Case> cases(const SuiteConfig&) {
  std::vector<Case> all;
  for (const auto& claim : claim_registry()) {
    const Claim* c = &claim;
    all.push_back({"claims/" + c->id, "claims", claim_header, [c] {
                     const ClaimResult r{c, cached_observation(*c, {})};
                     return std::vector<CsvRow>{{c->id, c->slide, c->quote, c->scope, c->statement,
                                                 verdict_name(c->expected), c->condition,
                                                 verdict_name(r.observed.verdict), r.passed() ? "1" : "0",
                                                 r.observed.detail, beyond_text(r.observed.beyond),
                                                 teacher_sentence(r), evidence_text(r.observed.evidence),
                                                 c->erratum}};
                   }});
    if (c->plot.xlabel.empty()) continue;
    all.push_back({"claims-evidence/" + c->id, "claims-evidence", evidence_header, [c] {
                     // Each series' points together, in their order: a curve joins consecutive rows
                     // of one series (interleaved, a renderer draws lone markers).
                     std::vector<std::string> order;
                     std::vector<CsvRow> rows;
                     for (const auto& p : cached_observation(*c, {}).points) {
                       if (std::find(order.begin(), order.end(), p.series) == order.end()) order.push_back(p.series);
                       rows.push_back({c->id, p.series, csv_number(p.x), csv_number(p.y)});
                     }
                     std::stable_sort(rows.begin(), rows.end(), [&](const CsvRow& a, const CsvRow& b) {
                       return std::find(order.begin(), order.end(), a[1]) < std::find(order.begin(), order.end(), b[1]);
                     });
                     return rows;
                   }});
  }
  return all;
}

// A series named after one solver ("midpoint", "kepler midpoint", "harmonic rk4 e=0.6") has
// that solver's look, as in every other figure, unless another series of the figure names the
// same solver (two series of one look would read as one): those, and the others, take the
// figure's palette in order, skipping the slots of the solvers drawn in their own look (a
// solver's look is the palette slot of its place in the registry). "" when it names none.
std::string solver_named_in(const std::string& series) {
  std::string solver;
  for (const auto& e : solver_registry()) {
    const std::string& n = e.name;
    for (size_t at = series.find(n); at != std::string::npos; at = series.find(n, at + 1)) {
      const bool starts = at == 0 || series[at - 1] == ' ';
      const bool ends = at + n.size() == series.size() || series[at + n.size()] == ' ' || series[at + n.size()] == ':';
      if (starts && ends && n.size() > solver.size()) solver = n;
    }
  }
  return solver;
}

std::vector<Look> series_looks(const std::vector<std::string>& series) {
  std::vector<std::string> solvers;
  for (const auto& s : series) solvers.push_back(solver_named_in(s));
  const auto alone = [&](size_t i) {
    return !solvers[i].empty() && std::count(solvers.begin(), solvers.end(), solvers[i]) == 1;
  };
  std::vector<int> taken;  // the registry places of the solvers drawn in their own look
  const auto& registry = solver_registry();
  for (size_t i = 0; i < series.size(); ++i)
    if (alone(i))
      taken.push_back(int(std::find_if(registry.begin(), registry.end(),
                                       [&](const SolverEntry& e) { return e.name == solvers[i]; }) - registry.begin()));
  std::vector<Look> looks;
  int slot = 0;
  for (size_t i = 0; i < series.size(); ++i) {
    if (alone(i)) {
      looks.push_back(solver_look(solvers[i]));
      continue;
    }
    while (std::find(taken.begin(), taken.end(), slot) != taken.end()) ++slot;
    looks.push_back(slot_look(slot++));
  }
  return looks;
}

// A claim's plot as a figure: one panel, a curve per series of its evidence, the axes the claim
// declares (ClaimPlot), the legend beside the plot.
Panel claim_panel(const Claim& claim, const CsvTable& part) {
  Panel p;
  p.x.label = claim.plot.xlabel, p.x.scale = claim.plot.logx ? Scale::log : Scale::linear;
  p.y.label = claim.plot.ylabel, p.y.scale = claim.plot.logy ? Scale::log : Scale::linear;
  // x over the claim's own points (its table holds every claim's).
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : part.records())
    if (r.text("x") != missing_value && (!claim.plot.logx || r.number("x") > 0))
      lo = std::min(lo, r.number("x")), hi = std::max(hi, r.number("x"));
  if (lo < hi) p.x.min = lo, p.x.max = hi;
  const auto names = distinct(part, "series");
  const auto looks = series_looks(names);
  for (size_t i = 0; i < names.size(); ++i) {
    const long n = std::count_if(part.rows.begin(), part.rows.end(),
                                 [&](const CsvRow& r) { return part.record(r).text("series") == names[i]; });
    p.series.push_back({.title = names[i],
                        .mark = Mark::line_and_points,
                        .look = looks[i],
                        .where = {{"id", claim.id}, {"series", names[i]}},
                        .x = "x",
                        .y = "y",
                        .marker_every = n > 40 ? int(n / 12) : 0});  // a dense series: a dozen markers
  }
  return p;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  const auto it = tables.find("claims-evidence");
  if (it == tables.end()) return all;
  for (const auto& claim : claim_registry()) {
    CsvTable part = it->second;
    std::erase_if(part.rows, [&](const CsvRow& r) { return part.record(r).text("id") != claim.id; });
    if (part.rows.empty()) continue;
    Figure f;
    f.name = "claim-" + claim.id;
    f.table = "claims-evidence";
    f.title = "Claim " + claim.id + ": " + claim.slide;
    const auto curves = curves_of(part, "series", "x", "y");
    f.caption = claim.plot.caption + range_sentence(curves, claim.plot.logy) + coincidence_sentence(curves);
    f.panels = {claim_panel(claim, part)};
    all.push_back(f);
  }
  return all;
}

// The errata: every claim with a correction whose observed verdict is REFUTED, i.e. every
// slide this run found wrong, with what was measured and the correction.
ReportTable errata_table(const CsvTable& claims, const ReportTable& claims_table) {
  ReportTable t{"Errata: slides found wrong",
                "Every claim of the notes that this run REFUTED and that comes with a correction: the "
                "slide's words, what was measured, and what the slide should say. Generated from the "
                "verdicts above: a claim that stops being refuted leaves the list.",
                {"claim", "slide and quote", "measured", "correction", "evidence"},
                {}};
  for (size_t k = 0; k < claims.rows.size(); ++k) {
    const CsvRecord r = claims.record(claims.rows[k]);
    if (r.text("erratum").empty() || r.text("observed") != verdict_name(Verdict::refuted)) continue;
    const CsvRow& shown = claims_table.rows[k];
    t.rows.push_back({shown[0], shown[1], shown[3], r.text("erratum"), shown[6]});
    t.row_figures.push_back(claims_table.row_figures[k]);
  }
  return t;
}

// The report's claims table: what the notes say, what is tested and with which thresholds,
// the verdicts and the evidence, numbers rounded to 3 significant digits (the CSV keeps
// every digit), and the claim's figure beside its row.
std::vector<ReportTable> report_tables(const Tables& tables) {
  const auto it = tables.find("claims");
  if (it == tables.end()) return {};
  const auto evidence = tables.find("claims-evidence");
  ReportTable t{"The course's claims",
                "Each claim of the notes: the slide and its words, the scope the slide speaks of (read in the "
                "context of its neighbouring slides) and the statement tested with its thresholds; the verdict on "
                "the slide's own assertion over that scope only (expected, with the reasoning in "
                "experiments/claims/<id>.cpp, and observed in this run, with the sentence saying which part holds "
                "when it DEPENDS); the findings the project adds beyond the slide, each with its own verdict; what "
                "a teacher can say, generated from the verdict and its evidence; and the evidence (numbers to 3 "
                "significant digits; claims/claims.csv keeps every digit).",
                {"claim", "slide and quote", "scope and statement tested", "verdict on the slide: expected, observed",
                 "beyond the slide", "a teacher can say", "evidence"},
                {}};
  for (const auto& r : it->second.records()) {
    const std::string& condition = r.text("condition");
    const bool as_expected = r.text("as_expected") == "1";
    t.rows.push_back({r.text("id"), r.text("slide") + ": \u201c" + r.text("quote") + "\u201d",
                      "scope: " + r.text("scope") + " Tested: " + round_numbers_in(r.text("statement"), 3),
                      "expected " + r.text("expected") +
                          (condition.empty() ? "" : " (" + round_numbers_in(condition, 3) + ")") + "; observed " +
                          r.text("observed") + (as_expected ? ", as expected" : ": MISMATCH") + ": " +
                          round_numbers_in(r.text("detail"), 3),
                      r.text("beyond").empty() ? "none" : round_numbers_in(r.text("beyond"), 3),
                      round_numbers_in(r.text("teacher_sentence"), 3), round_numbers_in(r.text("evidence"), 3)});
    const bool has_figure =
        evidence != tables.end() &&
        std::any_of(evidence->second.rows.begin(), evidence->second.rows.end(),
                    [&](const CsvRow& e) { return evidence->second.record(e).text("id") == r.text("id"); });
    t.row_figures.push_back(has_figure ? "claim-" + r.text("id") : "");
  }
  return {t, errata_table(it->second, t)};
}

}  // namespace

Experiment claims_experiment() {
  return {"claims", "The course's claims, checked",
          "Every claim of the course notes in experiments/claims/, decided by computation on every "
          "run (the same code as `solverlab claims`): expected and observed verdicts, and the data "
          "behind each.",
          cases, figures, {}, report_tables};
}

}  // namespace solverlab
