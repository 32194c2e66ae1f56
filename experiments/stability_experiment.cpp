// stability — the largest stable dt of every fixed-step solver (experiments/metrics/stability.h:
// unstable when the state is non-finite, |s|_inf > 1e6 (1 + |s0|_inf), the relative energy
// error exceeds 1, or a step fails; halving from dt_max = 8/omega_max, then bisection to
// 0.5 %; the search is repeated at 4T and a limit that falls below 0.8x there is
// "horizon-dependent": the method has no stability interval, only slow growth).
// Scenes:
//   harmonic (omega = 1), T = 50: the limit read as omega dt (theory: velocity Verlet 2,
//     rk4 2 sqrt 2, rk3 sqrt 3; euler and midpoint have none, Hairer & Wanner II, IV.2);
//   rope-chain over n in {4, 8, 16, 32} x K in {1e2, 1e4} ({4, 16} with --quick), T = 50
//     periods of the highest mode: the limit against the highest frequency omega_max, where
//     explicit methods follow dt = c / omega_max (euler, odeint-euler, gsl-rk2imp and
//     gsl-rk4imp left out there for cost, see skipped_on_rope_chain);
//   dahlquist y' = lambda y with lambda = -1 (negative real axis) and lambda = i (imaginary
//     axis): the limit is the stability interval |z| = h |lambda|. Without an energy the
//     criterion is a growth of 1e6, which |R| = 1 + d takes (T/h) ln(1 + d) = 14.5 to
//     reach: T = 2000 (500 with --quick) puts the limit within ~1 % (~3 %) of |R| = 1.
#include <algorithm>
#include <cmath>

#include "experiments/case_helpers.h"
#include "experiments/metrics/stability.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

const CsvRow header = {"scene", "solver", "family", "T", "omega_max", "max_stable_dt",
                       "omega_max_dt", "max_stable_dt_4T", "horizon_dependent",
                       "limit_above_search", "dt_max_searched"};
const std::string real_axis = "dahlquist lambda_re=-1 lambda_im=0";
const std::string imaginary_axis = "dahlquist lambda_re=0 lambda_im=1";

// rope-chain: the horizon holds 50 periods of the highest mode, so that every scene gives
// growth the same number of steps to show (a fixed T would give the softest chain ~10).
constexpr double rope_periods = 50;
// Left out on rope-chain, where their searches cost far more than all the others together:
// euler and odeint-euler have no stability interval on oscillations (harmonic shows it), so
// their horizon-bound 'limit' needs ~1e6 steps to find; GSL's implicit steppers refactor a
// dense Jacobian every step (both are measured on harmonic and dahlquist).
bool skipped_on_rope_chain(const std::string& solver) {
  return solver == "euler" || solver == "odeint-euler" || solver == "gsl-rk2imp" ||
         solver == "gsl-rk4imp";
}

struct StabilityScene {
  std::string table;
  Scene scene;
  double t_end;
};

std::vector<StabilityScene> scenes(bool quick) {
  std::vector<StabilityScene> all = {{"stability-harmonic", {"harmonic", {}}, 50}};
  // K outer, n inner: omega_max ~ 2 n sqrt(K) then increases along the table.
  for (const char* k : {"1e2", "1e4"})
    for (int n : quick ? std::vector<int>{4, 16} : std::vector<int>{4, 8, 16, 32})
    {
      Scene scene{"rope-chain", {"masses=" + std::to_string(n), std::string("stiffness=") + k}};
      const double omega = make_problem(scene.problem, scene.settings)->highest_frequency();
      all.push_back({"stability-rope-chain", scene, rope_periods * 2 * M_PI / omega});
    }
  const double t_dahlquist = quick ? 500 : 2000;
  all.push_back({"stability-dahlquist", {"dahlquist", {"lambda_re=-1", "lambda_im=0"}}, t_dahlquist});
  all.push_back({"stability-dahlquist", {"dahlquist", {"lambda_re=0", "lambda_im=1"}}, t_dahlquist});
  return all;
}

long solver_index(const std::string& solver) {
  const auto& r = solver_registry();
  return std::find_if(r.begin(), r.end(), [&](const SolverEntry& e) { return e.name == solver; }) - r.begin();
}

std::string optional_number(const std::optional<double>& x) {
  return x ? csv_number(*x) : missing_value;
}

std::vector<Case> cases(const SuiteConfig& config) {
  // (scene, solver) pairs; rope-chain solver-major, so each solver's rows are one curve.
  std::vector<std::pair<StabilityScene, std::string>> pairs, rope;
  for (const auto& s : scenes(config.quick)) {
    auto problem = make_problem(s.scene.problem, s.scene.settings);
    for (const auto& solver : solvers_for(*problem, SolverKind::fixed_step)) {
      if (s.scene.problem != "rope-chain") pairs.push_back({s, solver});
      else if (!skipped_on_rope_chain(solver)) rope.push_back({s, solver});
    }
  }
  std::stable_sort(rope.begin(), rope.end(), [](const auto& a, const auto& b) {
    return solver_index(a.second) < solver_index(b.second);
  });
  const auto after_harmonic = std::find_if(pairs.begin(), pairs.end(), [](const auto& p) {
    return p.first.scene.problem != "harmonic";
  });
  pairs.insert(after_harmonic, rope.begin(), rope.end());
  std::vector<Case> all;
  for (const auto& pair : pairs) {
    const auto& [s, solver] = pair;  // named copies below: clang 14 cannot capture bindings
    Case c;
    c.id = "stability/" + s.scene.id() + "/" + solver;
    c.table = s.table;
    c.header = header;
    c.run = [s = pair.first, solver = pair.second] {
      const Stability r = stability({s.scene.problem, s.scene.settings, solver, s.t_end});
      return std::vector<CsvRow>{
          {s.scene.label(), solver, solver_family(solver), csv_number(s.t_end),
           optional_number(r.omega_max), optional_number(r.max_stable_dt),
           optional_number(r.omega_max_dt), optional_number(r.max_stable_dt_4t),
           r.horizon_dependent ? "1" : "0", r.limit_above_search ? "1" : "0",
           csv_number(r.dt_max)}};
    };
    all.push_back(std::move(c));
  }
  return all;
}

// gnuplot: position(s) is the 1-based place of solver s in the list, for bar charts whose
// table holds several rows per solver.
std::string solver_positions(const std::vector<std::string>& solvers) {
  std::string words;
  for (const auto& s : solvers) words += (words.empty() ? "" : " ") + s;
  std::string tics;
  for (size_t i = 0; i < solvers.size(); ++i)
    tics += (i ? ", " : "") + gnuplot_quote(solvers[i]) + " " + std::to_string(i + 1);
  return "solvers = " + gnuplot_quote(words) +
         "\nposition(s) = sum [i=1:words(solvers)] (word(solvers, i) eq s ? i : 0)\n"
         "set xtics rotate by -40 left (" + tics + ")\nset xrange [0.3:" +
         std::to_string(solvers.size()) + ".7]\n";
}

// Bars of omega_max dt, in three kinds: a limit, a horizon-dependent value (at T, an
// artefact), and 'stable everywhere searched' (drawn up to the search's top, 8).
std::string bars(const std::string& where, const std::string& offset, const std::string& what,
                 const std::string& colour) {
  const std::string x = "(position(strcol(2)) " + offset + ")";
  const std::string prefix = what.empty() ? "" : what + ": ";
  const std::string select = "strcol(1) eq " + gnuplot_quote(where);
  return "data using " + x + ":(" + select + " && $9 == 0 && $10 == 0 ? $7 : NaN) with boxes "
         "fs solid 0.85 lc rgb '" + colour + "' title " + gnuplot_quote(prefix + "stability limit") +
         ", \\\n     data using " + x + ":(" + select + " && $9 == 1 ? $7 : NaN) with boxes fs "
         "pattern 4 lc rgb '" + colour + "' title " +
         gnuplot_quote(prefix + "horizon-dependent (value at T)") +
         ", \\\n     data using " + x + ":(" + select + " && $10 == 1 ? $7 : NaN) with boxes fs "
         "transparent solid 0.25 border lc rgb '" + colour + "' title " +
         gnuplot_quote(prefix + "stable up to the search top");
}

const std::string bar_axes =
    "set logscale y\nset yrange [1e-3:20]\nset format y '10^{%L}'\nset style fill solid border\n"
    "set key outside right top box opaque font ',10'\nset bmargin 8\n";

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  if (auto it = tables.find("stability-harmonic"); it != tables.end()) {
    const CsvTable& t = it->second;
    Figure f;
    f.name = "stability-harmonic";
    f.table = t.name;
    f.title = "Largest stable step on the harmonic oscillator (omega = 1, T = 50)";
    f.caption = "omega dt at the stability limit of every fixed-step solver, log scale. Theory: "
                "velocity Verlet and the symplectic methods 2, rk3 sqrt 3, rk4 2 sqrt 2 (gsl-rk4, "
                "two half steps, twice that). Hatched bars have no stability interval (euler, "
                "midpoint, Heun-like methods): the value is where slow growth reaches the criterion "
                "by T, and it shrinks with the horizon; pale bars never went unstable up to dt = 8. "
                "symplectic-euler's 1 is the energy criterion (its energy error oscillates with an "
                "amplitude ~ omega dt), not growth.";
    f.script = bar_axes + solver_positions(distinct(t, "solver")) + "set boxwidth 0.7\n" +
               "set ylabel 'omega dt at the limit (dimensionless)'\nset grid ytics\n"
               "set arrow from graph 0, first 2 to graph 1, first 2 nohead dt 2 lc rgb '#555555'\n"
               "set arrow from graph 0, first 2*sqrt(2) to graph 1, first 2*sqrt(2) nohead dt 3 lc rgb '#555555'\n"
               "plot " + bars("harmonic", "", "", "#0077BB") +
               ", \\\n     NaN with lines dt 2 lc rgb '#555555' title 'omega dt = 2 (Verlet)', \\\n"
               "     NaN with lines dt 3 lc rgb '#555555' title 'omega dt = 2 sqrt 2 (rk4)'";
    all.push_back(f);
  }
  if (auto it = tables.find("stability-rope-chain"); it != tables.end()) {
    for (const std::string family : {"hand-written", "library"}) {
      CsvTable part = it->second;
      std::erase_if(part.rows, [&](const CsvRow& r) {
        return (part.record(r).text("family") == "hand-written") != (family == "hand-written");
      });
      if (part.rows.empty()) continue;
      Figure f;
      f.name = "stability-rope-chain-" + family;
      f.table = part.name;
      f.title = "Largest stable step against the rope's highest frequency" +
                std::string(family == "hand-written" ? " (course's solvers)" : " (library references)");
      f.caption = "Largest stable dt on rope-chain (n = 4..32 masses, K = 1e2 and 1e4, T = 50 periods "
                  "of the highest mode) "
                  "against its highest frequency omega_max, log-log. Explicit solvers follow the "
                  "line dt = c / omega_max (omega_max dt constant); ringed points are "
                  "horizon-dependent, triangles were stable up to the top of the search (8 / omega_max). "
                  "At the softest chains few steps fit in T, so mild growth goes unseen and limits read high.";
      // Keep only this family's rows visible in the ring and triangle overlays too.
      const std::string mine = family == "hand-written" ? "strcol(3) eq 'hand-written'"
                                                        : "strcol(3) ne 'hand-written'";
      f.script = "set logscale xy\nset format xy '10^{%L}'\nset xlabel 'highest frequency ω_{max} (rad/s)'\n"
                 "set ylabel 'largest stable dt (s)'\nset key outside right top box opaque font ',10'\n" +
                 plot_per_value(part, "solver", "5", "$6", "linespoints") +
                 ", \\\n     data using 5:(" + mine + " && $9 == 1 ? $6 : NaN) with points pt 6 ps 2.2 "
                 "lc rgb 'black' title 'horizon-dependent', \\\n     data using 5:(" + mine +
                 " && $10 == 1 ? $6 : NaN) with points pt 8 ps 2.2 lc rgb 'black' title "
                 "'stable everywhere searched', \\\n     2/x with lines dt 2 lw 2 lc rgb '#555555' "
                 "title 'dt = 2 / ω_{max}'";
      all.push_back(f);
    }
  }
  if (auto it = tables.find("stability-dahlquist"); it != tables.end()) {
    const CsvTable& t = it->second;
    Figure f;
    f.name = "stability-dahlquist";
    f.table = t.name;
    f.title = "Stability intervals on y' = λ y (real and imaginary axes)";
    f.caption = "Largest stable |z| = h |lambda| along the negative real axis (lambda = -1, left "
                "bars) and the imaginary axis (lambda = i, right bars), log scale. Euler, midpoint "
                "and Heun have no imaginary interval (hatched: growth that only the horizon bounds); "
                "implicit methods are stable everywhere searched (pale bars, up to |z| = 8).";
    f.script = bar_axes + solver_positions(distinct(t, "solver")) + "set boxwidth 0.36\n" +
               "set ylabel 'largest stable |z| = h |lambda|'\nset grid ytics\nplot " +
               bars(real_axis, "- 0.19", "real axis", "#0077BB") + ", \\\n     " +
               bars(imaginary_axis, "+ 0.19", "imaginary axis", "#EE7733");
    all.push_back(f);
  }
  return all;
}

// The report's summary: one row per solver that ran on harmonic or dahlquist; 4 significant
// digits (the CSV keeps every digit).
std::string limit_text(const CsvTable* t, const std::string& scene, const std::string& solver) {
  if (!t) return "n/a";
  for (const auto& r : t->records()) {
    if (r.text("scene") != scene || r.text("solver") != solver) continue;
    if (r.text("max_stable_dt") == missing_value) return "unstable at every dt searched";
    if (r.text("limit_above_search") == "1") return "unbounded in search (>= " + r.text("omega_max_dt") + ")";
    const std::string limit = format_significant(r.number("omega_max_dt"), 4);
    if (r.text("horizon_dependent") == "1") return "horizon-dependent (" + limit + " at T=" + r.text("T") + ")";
    return limit;
  }
  return "n/a";
}

std::vector<ReportTable> report_tables(const Tables& tables) {
  const auto find = [&](const std::string& n) { auto it = tables.find(n); return it == tables.end() ? nullptr : &it->second; };
  const CsvTable* harmonic = find("stability-harmonic");
  const CsvTable* dahlquist = find("stability-dahlquist");
  std::vector<std::string> solvers;
  for (const CsvTable* t : {harmonic, dahlquist})
    if (t)
      for (const auto& s : distinct(*t, "solver"))
        if (std::find(solvers.begin(), solvers.end(), s) == solvers.end()) solvers.push_back(s);
  ReportTable r;
  r.title = "Stability limits";
  r.caption = "omega dt at the limit on harmonic (T=50), and the largest stable |z| along the "
              "negative real and the imaginary axis on dahlquist; n/a: the solver does not fit "
              "the problem (mechanical solvers on dahlquist).";
  r.header = {"solver", "harmonic omega dt", "real-axis |z|", "imaginary-axis |z|"};
  for (const auto& s : solvers)
    r.rows.push_back({s, limit_text(harmonic, "harmonic", s), limit_text(dahlquist, real_axis, s),
                      limit_text(dahlquist, imaginary_axis, s)});
  return {r};
}

}  // namespace

Experiment stability_experiment() {
  return {"stability", "Stability: the largest stable step",
          "Largest stable dt of every fixed-step solver (experiments/metrics/stability.h: blow-up by 1e6, "
          "energy error above 1, or a failed step; bisection to 0.5 %, repeated at 4T to flag "
          "horizon-dependent limits) on harmonic (T=50), on rope-chain against its highest "
          "frequency (n = 4..32, K = 1e2, 1e4, T = 50 periods of the highest mode), and on dahlquist along the negative real "
          "and the imaginary axis (T = 2000).",
          cases, figures, {}, report_tables};
}

}  // namespace solverlab
