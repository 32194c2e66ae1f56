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
    std::string plot;
    std::vector<Curve> drawn;  // the figure's curves, for the caption's measured sentence
    const char* colours[] = {palette_style(0).colour, palette_style(1).colour, palette_style(2).colour};
    const auto studied = methods();
    for (const auto& method : studied) {
      for (size_t i = 0; i < s.dts.size(); ++i) {
        // The dt as converge() rounded it, read back from the table.
        std::string dt;
        for (const auto& r : t.records())
          if (r.text("solver") == method && std::abs(r.number("dt") / s.dts[i] - 1) < 0.05) dt = r.text("dt");
        if (dt.empty()) continue;
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") +
                "data using 3:(strcol(2) eq " + gnuplot_quote(method) + " && strcol(4) eq " +
                gnuplot_quote(dt) + " ? $5 : NaN) with linespoints lw 2 pt " +
                (method == studied[0] ? "7" : "5 dt 2") + " lc rgb '" + colours[i] + "' title " +
                gnuplot_quote(method + ", dt = " + format_number(s.dts[i]));
        Curve c{method + ", dt = " + format_number(s.dts[i]), {}};
        for (const auto& r : t.records())
          if (r.text("solver") == method && r.text("dt") == dt && r.text("error") != missing_value)
            c.points.emplace_back(r.number("iterations"), r.number("error"));
        drawn.push_back(std::move(c));
      }
    }
    f.caption += range_sentence(drawn, true) + coincidence_sentence(drawn);
    f.script = "set logscale y\nset format y '10^{%L}'\nset xlabel 'backwind iterations k'\n"
               "set ylabel 'global error at T, max norm'\nset xrange [-0.5:" +
               std::to_string(max_iterations) + ".5]\nset xtics 0,2\nset mxtics 2\n"
               "set arrow from 1, graph 0 to 1, graph 1 nohead dt 3 lc rgb '#888888'\n"
               "set label 'k = 1' at 1.2, graph 0.96 tc rgb '#555555'\n" +
               (plot.empty() ? std::string("plot NaN notitle") : plot);
    all.push_back(f);
  }
  if (auto it = tables.find("backwind-iterations-extent"); it != tables.end()) {
    Figure f;
    f.name = "backwind-iterations-extent";
    f.table = it->second.name;
    f.title = "Stability intervals of the backwind methods against iterations k";
    // The dashed lines' colours, named in the caption from the same table the script uses.
    const auto studied = methods();
    std::vector<std::string> coloured, contracting;
    for (size_t m = 0; m < studied.size(); ++m) {
      coloured.push_back(studied[m] + " " + palette_colour_name(m));
      contracting.push_back(studied[m] + " " + iteration_of(studied[m]).contraction);
    }
    f.caption = "Largest |z| such that |R| <= 1 on the whole segment from 0 along the negative real "
                "axis (left) and the imaginary axis (right), measured from one step of the code, "
                "against k. Dashed lines, in each method's colour (" + comma_list(coloured) +
                "): where the fixed-point iteration stops contracting (" + comma_list(contracting) +
                "): past it the iteration diverges, so large k cannot be stable there.";
    std::string script = "set multiplot layout 1,2 title " + gnuplot_quote(f.title) +
                         " font ',14' noenhanced\nset xlabel 'backwind iterations k'\nset xrange [-0.5:" +
                         std::to_string(max_iterations) + ".5]\nset xtics 0,2\nset key inside bottom right box opaque font ',10'\n";
    const std::vector<std::pair<std::string, int>> axes = {{"negative real axis", 3}, {"imaginary axis", 4}};
    for (const auto& [axis, column] : axes) {
      script += "set title " + gnuplot_quote(axis) + "\nset ylabel " +
                gnuplot_quote("largest stable |z| along the " + axis) + "\nset yrange [0:3.4]\nplot ";
      for (size_t m = 0; m < studied.size(); ++m) {
        const std::string select = "strcol(1) eq " + gnuplot_quote(studied[m]);
        const std::string colour = std::string("lc rgb '") + palette_style(m).colour + "'";
        script += std::string(m ? ", \\\n     " : "") + "data using 2:(" + select + " ? $" +
                  std::to_string(column) + " : NaN) with linespoints lw 2 pt 7 " + colour + " title " +
                  gnuplot_quote(studied[m]) + ", \\\n     data using 2:(" + select + " ? $" +
                  std::to_string(column + 2) + " : NaN) with lines lw 1.5 dt 2 " + colour + " title " +
                  gnuplot_quote(studied[m] + ": contraction limit");
      }
      script += "\n";
    }
    f.script = script + "unset multiplot";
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
