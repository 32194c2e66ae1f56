// stability-regions — the region |R(z)| <= 1 of every one-step solver (one-step, fixed-step,
// not mechanical; hand-written and library), MEASURED from the code: one step of the solver
// on dahlquist with lambda = z, h = 1, y0 = 1 returns R(z) (experiments/metrics/stability_functions.h).
// Grid: Re z in [-6, 2] x Im z in [-6, 6], spacing 0.05 (0.1 with --quick): tall enough for
// GSL's rk4, whose two half steps reach Im z = +-4 sqrt 2. A point is
// stable when |R| <= 1 + 1e-12; a failed step (a Newton solve at a pole) counts as unstable.
// Overlay: the analytic curve |R(z)| = 1 by the boundary-locus method (roots of
// P(z) - e^(i theta) Q(z), 720 values of theta) for the solvers whose R = P/Q is known
// (each solver declares it in its own file: SolverProperties::stability_function). Where the map's colour break
// and the black curve part, the code is not the method its header describes.
#include <algorithm>
#include <cmath>

#include "experiments/case_helpers.h"
#include "experiments/metrics/stability_functions.h"
#include "solvers/registry.h"
#include "support/names.h"

namespace solverlab {
namespace {

const Box& box = stability_map_box;

const CsvRow boundary_header = {"solver", "re", "im"};

std::string grid_table(const std::string& solver) { return "stability-regions-" + solver; }

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  const double spacing = config.quick ? 0.1 : 0.05;
  for (const auto& solver : one_step_solvers()) {
    Case c;
    c.id = "stability-regions/" + solver;
    c.table = grid_table(solver);
    c.header = stability_map_header();
    c.run = [solver, spacing] { return stability_map_rows(solver, spacing); };
    all.push_back(std::move(c));
  }
  Case b;
  b.id = "stability-regions/analytic-boundary";
  b.table = "stability-regions-boundary";
  b.header = boundary_header;
  b.run = [] {
    std::vector<CsvRow> rows;
    for (const auto& solver : one_step_solvers()) {
      auto curve = declared_boundary_rows(solver, solver);
      rows.insert(rows.end(), curve.begin(), curve.end());
    }
    return rows;
  };
  all.push_back(std::move(b));
  return all;
}

// The colour scale of log10 |R|, clipped to [-2, 2] (stability_map_rows): blues where |R| < 1,
// reds where |R| > 1, the break at |R| = 1 (ColorBrewer's Blues and Reds, colorbrewer2.org).
ColourMap abs_r_map(const std::string& solver, bool bar) {
  return {.table = grid_table(solver),
          .x = "re",
          .y = "im",
          .value = "log10_abs_R_clipped",
          .label = "|R(z)|",
          .min = -2,
          .max = 2,
          .tics = {{-2, "0.01"}, {-1, "0.1"}, {0, "1"}, {1, "10"}, {2, "100"}},
          .stops = {{-2, "#08306b"}, {-1, "#4292c6"}, {-0.001, "#c6dbef"}, {0.001, "#fcbba1"}, {1, "#ef3b2c"},
                    {2, "#67000d"}},
          .bar = bar};
}

// One panel: the measured map of log10 |R| and, when known, the analytic |R| = 1 curve as
// points (the boundary locus gives them in theta order, one closed curve or several).
Panel region_panel(const std::string& solver, bool known, bool bar) {
  Panel p;
  p.title = solver;
  p.x.label = "Re z", p.x.min = box.re_min, p.x.max = box.re_max, p.x.tic_step = 2;
  p.y.label = "Im z", p.y.min = box.im_min, p.y.max = box.im_max, p.y.tic_step = 2;
  p.equal_aspect = true;
  p.colour_map = abs_r_map(solver, bar);
  if (known) {
    Look dots = highlight_look();
    dots.point_size = 0.25;
    p.series.push_back({.title = "",
                        .mark = Mark::points,
                        .look = dots,
                        .table = "stability-regions-boundary",
                        .where = {{"solver", solver}},
                        .x = "re",
                        .y = "im"});
  }
  p.key = KeyPlace::none;
  return p;
}

// Where the measured map and the method's formula agree, counted over the grid: the
// caption's sentence, so that "they coincide" is a measured fact, or says where it is not.
std::string agreement_sentence(const Tables& tables, const std::vector<std::string>& group) {
  std::vector<std::string> agree, unknown;
  std::string differ;
  size_t points = 0;
  for (const auto& solver : group) {
    const CsvTable& t = tables.at(grid_table(solver));
    long mismatches = 0;
    bool known = true;
    for (const auto& r : t.records()) {
      known = r.text("analytic_stable") != missing_value;
      if (!known) break;
      mismatches += r.text("analytic_stable") != r.text("stable");
    }
    points = t.rows.size();
    if (!known) unknown.push_back(solver);
    else if (mismatches == 0) agree.push_back(solver);
    else differ += (differ.empty() ? "" : "; ") + solver + " at " + std::to_string(mismatches);
  }
  std::string text;
  if (!agree.empty())
    text += " Measured and analytic regions agree at every one of the " + std::to_string(points) +
            " grid points for " + join_words(agree) + ".";
  if (!differ.empty()) text += " They differ (the code is not its formula) for " + differ + " grid points.";
  if (!unknown.empty()) text += " No formula is written for " + join_words(unknown) + ": its map alone.";
  return text;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<std::string> known;
  if (auto it = tables.find("stability-regions-boundary"); it != tables.end())
    known = distinct(it->second, "solver");
  // Panels of up to six solvers per figure, hand-written first, in registry order.
  std::vector<std::vector<std::string>> groups;
  std::string last_family;
  for (const auto& solver : one_step_solvers()) {
    if (!tables.count(grid_table(solver))) continue;
    const std::string family = solver_family(solver) == "hand-written" ? "hand-written" : "library";
    if (groups.empty() || family != last_family || groups.back().size() == 6) groups.push_back({});
    groups.back().push_back(solver);
    last_family = family;
  }
  std::vector<Figure> all;
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto& group = groups[g];
    const int columns = group.size() <= 2 ? int(group.size()) : 3;
    const int rows = int((group.size() + columns - 1) / columns);
    Figure f;
    f.name = "stability-regions-" + std::to_string(g + 1);
    f.table = grid_table(group[0]);
    std::string names;
    for (const auto& s : group) names += (names.empty() ? "" : ", ") + s;
    f.title = "Stability regions |R(z)| <= 1 measured from one step: " + names;
    std::vector<std::string> doubling;  // the steppers that declare step doubling
    for (const auto& s : group)
      if (make_solver(s)->properties().step_doubling) doubling.push_back(s);
    f.caption = "Colour: log10 |R(z)| of one step of the code on y' = z y (h = 1), clipped to "
                "[-2, 2]; blue is stable (|R| < 1), red unstable, the colour break is |R| = 1. "
                "Black dots: the analytic curve |R| = 1 from the method's formula (boundary locus).";
    if (!doubling.empty())
      f.caption += " " + join_words(doubling) + (doubling.size() == 1 ? " takes" : " take") +
                   " two half steps per step (docs/library-traps.md), whose formula is R(z/2)^2.";
    f.caption += agreement_sentence(tables, group);
    // Panels are 8 x 12 (Re x Im) at equal scale: 330 x 470 pixels each leave no blank band.
    f.height = 150 + 470 * rows;
    f.width = 160 + 330 * columns;
    f.columns = columns;
    for (size_t i = 0; i < group.size(); ++i) {
      const bool is_known = std::find(known.begin(), known.end(), group[i]) != known.end();
      f.panels.push_back(region_panel(group[i], is_known, i + 1 == group.size()));
    }
    all.push_back(f);
  }
  return all;
}

}  // namespace

Experiment stability_regions_experiment() {
  return {"stability-regions", "Stability regions measured from the code",
          "For each one-step solver, |R(z)| on a grid over Re z in [-6, 2], Im z in [-6, 6] "
          "(spacing 0.05: 161 x 241 points; 0.1 and 81 x 121 with --quick), measured by one step of the code on y' = z y with h = 1, with the "
          "analytic curve |R| = 1 (boundary locus of the method's known R = P/Q) overlaid.",
          cases, figures};
}

}  // namespace solverlab
