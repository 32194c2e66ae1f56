// backwind-iterations — the course's iterative backwind methods against their number of
// corrections k = 0..20 ("backwind-euler:iterations=k", "backwind-midpoint:iterations=k").
// The course claims "First iteration often works best; errors can GROW with excess
// iterations" (notes, "Iterative Backwind Method"). Theory (solvers/backwind_euler.cpp,
// backwind_midpoint.cpp): backwind-euler is forward Euler at k = 0, Heun (order 2) at k = 1
// and order 1 for k >= 2, tending to implicit Euler while the fixed-point iteration
// contracts, i.e. while |1 + z| < 2 (z = h lambda); backwind-midpoint is order 2 for every k
// and contracts while |1 - P(z)/2| < 1, P = 1 - z + z^2/2.
// (a) Global error at T against k at three dt: harmonic (omega = 1) T = 10, dt = 0.1, 0.03,
//     0.01; kepler (e = 0.6) one orbit, dt = 0.01, 0.003, 0.001 (experiments/metrics/convergence.h
//     measures it against the exact solution).
// (b) The stability interval that starts at the origin along the negative real and the
//     imaginary axis against k, measured from one step on dahlquist (stability_functions.h:
//     |R| <= 1 + 1e-12, 1 + 1e-15 at the first point, on a grid of 0.01, refined to 1e-6), with the contraction limits as
//     reference lines: backwind-euler |1 + z| < 2 gives 3 (real) and sqrt 3 (imaginary);
//     backwind-midpoint gives sqrt 7 - 1 (real) and sqrt(2 sqrt 7 - 4) (imaginary).
#include <array>
#include <cmath>
#include <optional>

#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "experiments/metrics/convergence.h"
#include "experiments/metrics/stability_functions.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {
namespace {

constexpr int max_iterations = 20;
// The methods studied: every solver that declares a fixed-point iteration
// (SolverProperties::iteration, the course's backwind corrections), in registry order.
std::vector<std::string> methods() {
  std::vector<std::string> names;
  for (const auto& e : solver_registry())
    if (e.properties.iteration) names.push_back(e.name);
  return names;
}

const FixedPointIteration& iteration_of(const std::string& method) {
  return *find_solver(method).properties.iteration;
}

struct ErrorScene {
  Scene scene;
  double t_end;
  std::vector<double> dts;
};

// Every scene that declares an iteration study (experiments/suite_use.h, IterationStudy).
std::vector<ErrorScene> scenes() {
  std::vector<ErrorScene> all;
  for (const auto& d : declared_scenes(&SuiteUse::iterations))
    all.push_back({d.scene, d.use.horizon.in_time(*make_scene(d.scene)), d.use.dts});
  return all;
}

std::string spec(const std::string& method, int k) {
  return method + ":" + iteration_of(method).option + "=" + std::to_string(k);
}

// Where the iteration stops contracting along each axis (closed forms in the header).
struct Contraction {
  double real, imaginary;
};
Contraction contraction(const std::string& method) {
  const FixedPointIteration& it = iteration_of(method);
  return {it.real_extent, it.imaginary_extent};
}

std::string comma_list(const std::vector<std::string>& parts) {
  std::string text;
  for (const auto& p : parts) text += (text.empty() ? "" : ", ") + p;
  return text;
}

// The caption's theory, from each method's declaration: what one correction gives and
// what the iteration tends to.
std::string theory_sentence() {
  std::string text;
  for (const auto& method : methods()) {
    const FixedPointIteration& it = iteration_of(method);
    text += (text.empty() ? " Theory: " : "; ") + method +
            (it.first.empty() ? "" : " is " + it.first + " at k = 1 and") + " tends to " + it.limit +
            " as k grows, where the iteration converges (" + it.contraction + ")";
  }
  return text.empty() ? text : text + ".";
}

const CsvRow error_header = {"scene", "solver", "iterations", "dt", "error", "f_evals", "fitted_order"};
const CsvRow extent_header = {"solver", "iterations", "real_extent", "imaginary_extent",
                              "contraction_real", "contraction_imaginary"};

std::vector<Case> cases(const SuiteConfig& config) {
  std::vector<Case> all;
  const int step = config.quick ? 2 : 1;  // --quick: even k only, plus k = 1
  std::vector<int> ks;
  for (int k = 0; k <= max_iterations; ++k)
    if (k % step == 0 || k == 1) ks.push_back(k);
  for (const auto& s : scenes()) {
    for (const auto& method : methods()) {
      Case c;
      c.id = "backwind-iterations/" + s.scene.id() + "/" + method;
      c.table = "backwind-iterations-error-" + s.scene.table_name();
      c.header = error_header;
      c.run = [s, method, ks] {
        // Rows grouped by dt (then k), so that each figure curve is one contiguous run.
        std::vector<std::vector<CsvRow>> by_dt(s.dts.size());
        for (int k : ks) {
          const Convergence r = converge({s.scene.problem, s.scene.settings, spec(method, k), s.dts, s.t_end});
          for (size_t i = 0; i < r.dts.size(); ++i)  // r.dts decreasing, as s.dts
            by_dt[i].push_back({s.scene.label(), method, std::to_string(k), csv_number(r.dts[i]),
                                csv_number(r.errors[i]), std::to_string(r.f_evals[i]),
                                r.order ? csv_number(*r.order) : missing_value});
        }
        std::vector<CsvRow> rows;
        for (auto& part : by_dt) rows.insert(rows.end(), part.begin(), part.end());
        return rows;
      };
      all.push_back(std::move(c));
    }
  }
  for (const auto& method : methods()) {
    Case c;
    c.id = "backwind-iterations/extent/" + method;
    c.table = "backwind-iterations-extent";
    c.header = extent_header;
    c.run = [method] {
      std::vector<CsvRow> rows;
      const Contraction limit = contraction(method);
      for (int k = 0; k <= max_iterations; ++k) {
        const double re = stability_extent(spec(method, k), {-1, 0}, 8);
        const double im = stability_extent(spec(method, k), {0, 1}, 8);
        rows.push_back({method, std::to_string(k), csv_number(re), csv_number(im),
                        csv_number(limit.real), csv_number(limit.imaginary)});
      }
      return rows;
    };
    all.push_back(std::move(c));
  }
  return all;
}

// k = 0 .. max_iterations, every other one named.
Axis iterations_axis() {
  Axis a;
  a.label = "backwind iterations k", a.min = -0.5, a.max = max_iterations + 0.5, a.tic_step = 2;
  return a;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& s : scenes()) {
    auto it = tables.find("backwind-iterations-error-" + s.scene.table_name());
    if (it == tables.end()) continue;
    const CsvTable& t = it->second;
    Figure f;
    f.name = t.name;
    f.table = t.name;
    f.title = "Backwind methods on " + s.scene.label() + ": global error at T against iterations k";
    f.caption = "Error at T (max norm, against the exact solution) against the number of backwind "
                "corrections k, one curve per method and step size." + theory_sentence();
    Panel p;
    p.x = iterations_axis();
    p.y.label = "global error at T, max norm", p.y.scale = Scale::log;
    std::vector<Curve> drawn;  // the figure's curves, for the caption's measured sentence
    const auto studied = methods();
    for (size_t m = 0; m < studied.size(); ++m) {
      const std::string& method = studied[m];
      for (size_t i = 0; i < s.dts.size(); ++i) {
        // The dt as converge() rounded it, read back from the table.
        std::string dt;
        for (const auto& r : t.records())
          if (r.text("solver") == method && std::abs(r.number("dt") / s.dts[i] - 1) < 0.05) dt = r.text("dt");
        if (dt.empty()) continue;
        const std::string title = method + ", dt = " + format_number(s.dts[i]);
        p.series.push_back({.title = title, .mark = Mark::line_and_points, .look = slot_look(int(m * s.dts.size() + i)),
                            .where = {{"solver", method}, {"dt", dt}}, .x = "iterations", .y = "error"});
        Curve c{title, {}};
        for (const auto& r : t.records())
          if (r.text("solver") == method && r.text("dt") == dt && r.text("error") != missing_value)
            c.points.emplace_back(r.number("iterations"), r.number("error"));
        drawn.push_back(std::move(c));
      }
    }
    p.lines.push_back({.vertical = true, .at = 1, .title = "k = 1: one correction"});
    f.caption += range_sentence(drawn, true) + coincidence_sentence(drawn);
    f.panels = {p};
    all.push_back(f);
  }
  if (auto it = tables.find("backwind-iterations-extent"); it != tables.end()) {
    Figure f;
    f.name = "backwind-iterations-extent";
    f.table = it->second.name;
    f.title = "Stability intervals of the backwind methods against iterations k";
    const auto studied = methods();
    std::vector<std::string> contracting;
    for (const auto& m : studied) contracting.push_back(m + " " + iteration_of(m).contraction);
    f.caption = "Largest |z| such that |R| <= 1 on the whole segment from 0 along the negative real "
                "axis (left) and the imaginary axis (right), measured from one step of the code, "
                "against k. Dashed lines, in each method's look: where the fixed-point iteration stops "
                "contracting (" + comma_list(contracting) + "): past it the iteration diverges, so large k "
                "cannot be stable there.";
    const CsvTable& t = it->second;
    const std::vector<std::array<std::string, 3>> axes = {{"negative real axis", "real_extent", "contraction_real"},
                                                          {"imaginary axis", "imaginary_extent", "contraction_imaginary"}};
    for (const auto& [axis, extent, limit] : axes) {
      Panel p;
      p.title = axis;
      p.x = iterations_axis();
      p.y.label = "largest stable |z| along the " + axis, p.y.min = 0, p.y.max = 3.4;
      for (size_t m = 0; m < studied.size(); ++m) {
        p.series.push_back({.title = studied[m], .mark = Mark::line_and_points, .look = slot_look(int(m)),
                            .where = {{"solver", studied[m]}}, .x = "iterations", .y = extent});
        for (const auto& r : t.records())
          if (r.text("solver") == studied[m]) {
            p.lines.push_back({.at = r.number(limit), .title = studied[m] + ": contraction limit", .look = slot_look(int(m))});
            break;
          }
      }
      p.key = KeyPlace::below;
      f.panels.push_back(std::move(p));
    }
    f.columns = 2;
    f.shared_key = true;  // both panels draw the same curves and lines
    all.push_back(f);
  }
  return all;
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  std::vector<ReportTable> out;
  ReportTable errors{"Backwind iterations: best k per step size",
                     "The k with the smallest error at T for each method and dt, and the errors at "
                     "k = 1 and k = 20.",
                     {"scene", "solver", "dt", "best k", "error at best k", "error at k=1", "error at k=20"},
                     {}};
  for (const auto& s : scenes()) {
    auto it = tables.find("backwind-iterations-error-" + s.scene.table_name());
    if (it == tables.end()) continue;
    for (const auto& method : methods()) {
      for (const auto& dt : distinct(it->second, "dt")) {
        std::optional<CsvRecord> best;
        std::string at1 = missing_value, at20 = missing_value;
        for (const auto& r : it->second.records()) {
          if (r.text("solver") != method || r.text("dt") != dt) continue;
          if (r.text("iterations") == "1") at1 = r.text("error");
          if (r.text("iterations") == std::to_string(max_iterations)) at20 = r.text("error");
          if (r.text("error") != missing_value && (!best || r.number("error") < best->number("error"))) best = r;
        }
        const auto shown = [](const std::string& x) { return csv_significant(x, 4); };  // for the report
        if (best)
          errors.rows.push_back({s.scene.label(), method, shown(dt), best->text("iterations"),
                                 shown(best->text("error")), shown(at1), shown(at20)});
      }
    }
  }
  if (!errors.rows.empty()) out.push_back(errors);
  if (auto it = tables.find("backwind-iterations-extent"); it != tables.end()) {
    ReportTable extent{"Backwind iterations: stability intervals",
                       "Largest stable |z| from the origin along the negative real / the imaginary "
                       "axis (measured from one step), and where the iteration stops contracting.",
                       {"solver", "k=0", "k=1", "k=2", "k=5", "k=20", "contraction limit"},
                       {}};
    for (const auto& method : methods()) {
      CsvRow row = {method};
      const auto pair = [](double real, double imaginary) {
        return format_significant(real, 4) + " / " + format_significant(imaginary, 4);
      };
      for (int k : {0, 1, 2, 5, 20})
        for (const auto& r : it->second.records())
          if (r.text("solver") == method && r.text("iterations") == std::to_string(k))
            row.push_back(pair(r.number("real_extent"), r.number("imaginary_extent")));
      const Contraction c = contraction(method);
      row.push_back(pair(c.real, c.imaginary));
      extent.rows.push_back(row);
    }
    out.push_back(extent);
  }
  return out;
}

}  // namespace

Experiment backwind_iterations_experiment() {
  return {"backwind-iterations", "Backwind methods: how many iterations?",
          join_words(methods()) + " with k = 0..20 corrections: global error at T "
          "against k on " + declared_text(declared_scenes(&SuiteUse::iterations), [](const auto& d) {
            std::vector<std::string> dts;
            for (double dt : d.use.dts) dts.push_back(format_number(dt));
            return "T = " + d.use.horizon.text(*make_scene(d.scene)) + ", dt = " + join_words(dts);
          }) + ", and the "
          "stability interval along the negative real and imaginary axes against k, measured from "
          "one step on the test equation y' = lambda y, with the fixed-point iteration's contraction limit.",
          cases, figures, {}, report_tables};
}

}  // namespace solverlab
