// convergence — global error at a fixed horizon T against dt, log-log, per problem,
// for every fixed-step solver (hand-written and library), with the order fitted by
// least squares over the asymptotic window (experiments/metrics/order_window.h: below 1e-1,
// down to the truth's or round-off's floor).
// Scenes, horizons and step ranges: every scene that declares a convergence sweep
// (experiments/suite_use.h, in the scene's own file). Step sizes: 10 log-spaced (5 with --quick)
// over the declared range, chosen per scene so that the errors run from ~1e-1 to round-off.
#include <cmath>

#include <algorithm>
#include <cctype>
#include <map>

#include "experiments/axis_range.h"
#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/metrics/convergence.h"
#include "experiments/metrics/order_note.h"
#include "experiments/metrics/round_off.h"
#include "experiments/metrics/truth.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

std::vector<Declared<StepSweep>> scenes() { return declared_scenes(&SuiteUse::convergence); }

const CsvRow header = {"scene", "solver", "family", "declared_order", "dt", "error", "f_evals",
                       "fitted_order", "in_window", "roundoff", "reference_error_bar", "truth",
                       "order_flag", "order_note", "slope_dropped"};

std::vector<Case> cases(const SuiteConfig& config) {
  return cases_per_scene_and_solver("convergence", scenes(), header,
      [quick = config.quick](const auto& s, const std::string& solver) {
        const int n = quick ? 5 : 10;
        const StepSweep& sweep = s.use;
        const double dt_min = quick || sweep.dt_min_full == 0 ? sweep.dt_min : sweep.dt_min_full;
        std::vector<double> dts;
        for (int i = 0; i < n; ++i) dts.push_back(dt_min * std::pow(sweep.dt_max / dt_min, double(i) / (n - 1)));
        // Newton-based solvers stop at the scene's floor for them, as in work-precision (each
        // of their steps costs a Jacobian, a factorisation and several f-evaluations).
        if (sweep.newton_dt_min > 0 && make_solver(solver)->properties().iterates_to_convergence)
          std::erase_if(dts, [&](double dt) { return dt < sweep.newton_dt_min * (1 - 1e-12); });
        const double t_end = sweep.horizon.in_time(*make_scene(s.scene));
        const Convergence c = converge({s.scene.problem, s.scene.settings, solver, dts, t_end});
        const std::string note = order_note(c);
        const std::vector<bool> dropped = slope_dropped(c.dts, c.errors, c.declared_order);
        std::vector<CsvRow> rows;
        for (size_t i = 0; i < c.dts.size(); ++i) {
          const bool in_window = c.window_dt_max && c.dts[i] <= *c.window_dt_max &&
                                 c.dts[i] >= *c.window_dt_min;
          const bool roundoff = c.roundoff_dt && c.dts[i] <= *c.roundoff_dt;
          rows.push_back({s.scene.label(), solver, solver_family(solver),
                          std::to_string(c.declared_order), csv_number(c.dts[i]),
                          csv_number(c.errors[i]), std::to_string(c.f_evals[i]),
                          c.order ? csv_number(*c.order) : missing_value, in_window ? "1" : "0",
                          roundoff ? "1" : "0", csv_number(c.reference_error_bar), c.truth,
                          note.empty() ? "0" : "1", note, dropped[i] ? "1" : "0"});
        }
        return rows;
      });
}

// The rings' rule (experiments/metrics/round_off.h, slope_dropped) and, per solver, the
// largest dt ringed, from the table's column.
std::string rings_sentence(const CsvTable& t) {
  std::string ringed;
  for (const auto& solver : distinct(t, "solver")) {
    double largest = 0;
    for (const auto& r : t.records())
      if (r.text("solver") == solver && r.text("slope_dropped") == "1") largest = std::max(largest, r.number("dt"));
    if (largest > 0) ringed += (ringed.empty() ? "" : "; ") + solver + " " + format_significant(largest, 2);
  }
  return "Black rings: points whose local slope from the next coarser point is below " +
         format_number(slope_drop_fraction) + " x the declared order (a point still falling at its order is "
         "not ringed, however small its error); " + (ringed.empty() ? std::string("no point is ringed.") : "the largest ringed dt per solver: " + ringed + ".");
}

// Said wherever a measured error falls below the truth's error bar: the truth cannot
// measure it (experiments/metrics/truth.h: truth_insufficient_for).
std::string insufficient_truth_sentence(const CsvTable& part) {
  const double bar = part.row(0).number("reference_error_bar");
  double smallest = INFINITY;
  for (const auto& r : part.records())
    if (r.text("error") != missing_value) smallest = std::min(smallest, r.number("error"));
  if (!(bar > 0) || !(smallest < bar)) return "";
  std::string words = truth_insufficient_for(bar, smallest);
  words[0] = char(std::toupper(static_cast<unsigned char>(words[0])));
  return " " + words + " (the smallest error here): errors below " + format_number(bar) + " are not measured.";
}

// An error above this is a blow-up, 100 times the top of the asymptotic window (errors below
// 1e-1: experiments/metrics/order_window.cpp): its point is drawn as a ring at the top of the
// axis, so that one blown-up run does not stretch the axis over ten empty decades.
constexpr double blow_up_error = 10;

// The axes' ranges, whole decades around the step sizes and around the finite errors (those
// above blow_up_error counted as blow_up_error) and the reference's error bar `floor` (0: none).
struct Range {
  std::optional<double> dt_min, dt_max, error_min, error_max;
};
Range error_range(const CsvTable& part, double floor) {
  std::vector<double> dts, errors = {floor};
  for (const auto& r : part.records()) {
    dts.push_back(r.number("dt"));
    if (r.text("error") != missing_value) errors.push_back(std::min(r.number("error"), blow_up_error));
  }
  Range range;
  if (const auto d = decades_around(dts)) range.dt_min = (*d)[0], range.dt_max = (*d)[1];
  if (const auto e = decades_around(errors)) range.error_min = (*e)[0], range.error_max = (*e)[1];
  return range;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& [name, table] : tables) {
    // One figure for the course's hand-written solvers, one for the library references.
    for (const std::string family : {"hand-written", "library"}) {
      CsvTable part = table;
      std::erase_if(part.rows, [&](const CsvRow& r) {
        return (part.record(r).text("family") == "hand-written") != (family == "hand-written");
      });
      // A solver with no finite error at any dt (it blew up or failed at every step size) has
      // no curve: it is named in the caption instead of standing in the legend with nothing drawn.
      std::vector<std::string> undrawn;
      for (const auto& solver : distinct(part, "solver")) {
        const auto records = part.records();
        if (std::none_of(records.begin(), records.end(), [&](const CsvRecord& r) {
              return r.text("solver") == solver && r.text("error") != missing_value;
            }))
          undrawn.push_back(solver);
      }
      std::erase_if(part.rows, [&](const CsvRow& r) {
        return std::find(undrawn.begin(), undrawn.end(), part.record(r).text("solver")) != undrawn.end();
      });
      if (part.rows.empty()) continue;
      const std::string undrawn_sentence =
          undrawn.empty() ? std::string()
                          : " Not drawn, with no finite error at any dt (a blow-up or a failure at every step size): " +
                                join_words(undrawn) + ".";
      std::map<std::string, std::string> legend;  // solver -> its legend text
      for (const auto& solver : distinct(part, "solver")) {
        // The order as every table rounds it, and the declared one where they differ.
        std::string order = "n/a";
        for (const auto& r : part.records())
          if (r.text("solver") == solver && r.text("fitted_order") != missing_value)
            order = format_order(r.number("fitted_order")) +
                    (r.text("order_flag") == "1" ? ", declared " + r.text("declared_order") : "");
        legend[solver] = solver + " (p = " + order + ")";
      }
      const std::string scene = part.row(0).text("scene");
      const std::string floor = part.row(0).text("reference_error_bar");
      const bool exact = part.row(0).text("truth") != "reference";  // exact or published: no error bar
      Figure f;
      f.name = name + "-" + family;
      f.table = name;
      f.title = "Convergence on " + scene + (family == "hand-written" ? ": the course's hand-written solvers" : ": Boost.Odeint and GSL fixed-step references");
      const auto records = part.records();
      const Range range = error_range(part, exact ? 0 : std::stod(floor));
      std::vector<std::string> blown_up;
      for (const auto& r : records)
        if (r.text("error") != missing_value && r.number("error") > blow_up_error &&
            std::find(blown_up.begin(), blown_up.end(), r.text("solver")) == blown_up.end())
          blown_up.push_back(r.text("solver"));
      f.caption = "Global error at the horizon against the step size, log-log; the legend gives "
                  "each solver's order fitted over its asymptotic window, and its declared order where "
                  "they differ by more than " + format_order(order_tolerance) + ". Slopes are the orders: "
                  "a solver whose line flattens at small dt has reached round-off or the truth's floor. " +
                  (exact ? "Errors are measured against " + truth_words(part.row(0).text("truth")) + ". "
                         : "Errors are measured against the " + truth_label() + " reference, whose error bar is the "
                           "dashed floor. ") + rings_sentence(part) + insufficient_truth_sentence(part) +
                  coincidence_sentence(curves_of(part, "solver", "dt", "error")) + undrawn_sentence +
                  (blown_up.empty() ? std::string()
                                    : " Errors above " + format_number(blow_up_error) + " (blown up) run off the top, "
                                      "each marked there by a grey ring: " + join_words(blown_up) + ".");
      // One panel for the symplectic solvers and one for the others (at most 8 curves each),
      // on the same axes.
      std::vector<std::string> groups[2];
      for (const auto& solver : distinct(part, "solver"))
        groups[make_solver(solver)->properties().symplectic ? 1 : 0].push_back(solver);
      const std::string unit = make_problem(scene.substr(0, scene.find(' ')), {})->time_unit();
      for (int g = 0; g < 2; ++g) {
        if (groups[g].empty()) continue;
        Panel p;
        p.title = groups[1].empty() ? "" : g == 1 ? "symplectic" : "not symplectic";
        p.x = {.label = "step size dt (" + unit + ")", .scale = Scale::log, .min = range.dt_min, .max = range.dt_max};
        p.y = {.label = "global error at T, max norm", .scale = Scale::log, .min = range.error_min, .max = range.error_max};
        std::vector<std::array<double, 2>> ends;  // the blown-up points, drawn at the top
        bool dropped = false;
        for (const auto& solver : groups[g]) {
          p.series.push_back({.title = legend.at(solver),
                              .mark = Mark::line_and_points, .look = solver_look(solver),
                              .where = {{"solver", solver}}, .x = "dt", .y = "error"});
          for (const auto& r : records) {
            if (r.text("solver") != solver) continue;
            dropped = dropped || r.text("slope_dropped") == "1";
            if (r.text("error") != missing_value && r.number("error") > blow_up_error)
              ends.push_back({r.number("dt"), blow_up_error});
          }
        }
        if (dropped) {
          for (const auto& solver : groups[g])
            p.series.push_back({.title = "slope dropped", .mark = Mark::points, .look = highlight_look(),
                                .where = {{"solver", solver}, {"slope_dropped", "1"}}, .x = "dt", .y = "error"});
        }
        Look ring = reference_look();
        ring.point_size = 2;
        if (!ends.empty())
          p.series.push_back({.title = "blew up: error above " + format_number(blow_up_error), .mark = Mark::points,
                              .look = ring, .points = ends});
        if (!exact) p.lines.push_back({.at = std::stod(floor), .title = "reference error bar"});
        p.key = KeyPlace::below;
        f.panels.push_back(std::move(p));
      }
      f.columns = int(f.panels.size());
      f.width = f.panels.size() > 1 ? 1400 : 1000;
      f.height = 760;
      all.push_back(f);
    }
  }
  return all;
}

}  // namespace

Experiment convergence_experiment() {
  return {"convergence", "Convergence: error against step size",
          "Global error at a fixed horizon against dt for every fixed-step solver, with the order "
          "fitted by least squares over the asymptotic window (errors below 1e-1, down to the first "
          "within 100x the truth's error bar or below the rounding the run's steps accumulate). Horizons: " +
              declared_text(scenes(), [](const auto& d) { return "T = " + d.use.horizon.text(*make_scene(d.scene)); }) + ".",
          cases, figures};
}

}  // namespace solverlab
