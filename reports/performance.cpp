// See performance.h. Reads Google Benchmark 1.7's CSV: a header line starting "name,"
// (context lines before it, if a version writes any, are skipped), benchmark names
// "kind/solver/library/problem/n" + "/min_time:0.050" (from MinTime) with "_median" etc.
// appended under repetitions, times
// in the unit of column time_unit, user counters (dim, f_per_step) as extra columns.
#include "reports/performance.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <tuple>

#include "support/csv.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

double state_passes_per_step(const std::string& solver) {
  // euler: f 2 + (s2 = s1 + h k1) 3. midpoint: 2 f 4 + sM 3 + s2 3. rk4: 4 f 8 +
  // 3 stages x 3 + (s2 = s1 + h/6 (k1 + 2 k2 + 2 k3 + k4)) 6. ab2: f 2 + (s1, f1, f0 -> s2)
  // 4. velocity-verlet on half-sized arrays: acceleration 3 + q2 4 + v_predicted 3 + v2 4
  // halves = 7 states.
  static const std::map<std::string, double> passes = {
      {"euler", 5}, {"midpoint", 10}, {"rk4", 23}, {"ab2", 6}, {"velocity-verlet", 7}};
  auto it = passes.find(solver);
  return it == passes.end() ? 0 : it->second;
}

namespace {

double to_ns(double value, const std::string& unit) {
  if (unit == "ns") return value;
  if (unit == "us") return value * 1e3;
  if (unit == "ms") return value * 1e6;
  return value * 1e9;  // "s"
}

// A counter column may be absent (a run without it) or empty (a row that has none): NaN.
double number(const CsvTable& table, const CsvRecord& row, const std::string& column) {
  if (table.column(column) < 0 || row.text(column).empty()) return NAN;
  try {
    return std::stod(row.text(column));
  } catch (...) {
    return NAN;
  }
}

// The hand-written solver a library stepper is paired with (solverlab_bench.cpp).
std::string counterpart(const std::string& solver) {
  if (solver == "rk2") return "midpoint";
  if (solver == "rosenbrock4" || solver == "rk1imp") return "implicit-euler";
  return solver;
}

struct Measured {
  double ns = NAN, bytes_per_second = NAN, dim = NAN, f_per_step = NAN;
};

}  // namespace

std::optional<CsvTable> performance_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line, text;
  bool header = false;
  while (std::getline(in, line)) {
    if (!header && line.rfind("name,", 0) != 0) continue;  // context lines
    header = true;
    text += line + "\n";
  }
  CsvTable raw;
  try {
    raw = parse_csv(text, path);
  } catch (...) {
    return std::nullopt;
  }
  if (raw.column("name") < 0 || raw.column("cpu_time") < 0 || raw.column("time_unit") < 0) return std::nullopt;
  const bool has_errors = raw.column("error_occurred") >= 0;

  // key (kind, solver, library, problem, n) -> median (or the single run).
  using Key = std::tuple<std::string, std::string, std::string, std::string, long>;
  std::map<Key, Measured> m;
  for (const auto& row : raw.records()) {
    if (has_errors && row.text("error_occurred") == "true") continue;
    std::string name = row.text("name");
    bool median = false;
    for (const char* suffix : {"_mean", "_stddev", "_cv", "_median"}) {
      const std::string s(suffix);
      if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
        if (s != "_median") name.clear();
        else name.resize(name.size() - s.size()), median = true;
        break;
      }
    }
    auto f = split_list(name, '/');  // "" (a _mean row) is one empty part: skipped below
    if (!f.empty() && f.back().rfind("min_time:", 0) == 0) f.pop_back();  // MinTime() adds it
    if (f.size() != 5) continue;
    const Key key{f[0], f[1], f[2], f[3], std::stol(f[4])};
    if (!median && m.count(key)) continue;  // a median already read wins over single runs
    m[key] = {to_ns(number(raw, row, "cpu_time"), row.text("time_unit")), number(raw, row, "bytes_per_second"),
              number(raw, row, "dim"), number(raw, row, "f_per_step")};
  }

  CsvTable t;
  t.name = "performance";
  t.header = {"solver", "pair", "library", "problem", "n", "dim", "ns_per_step", "f_per_step", "f_ns",
              "overhead", "ns_per_f", "ratio", "triad_gbps", "state_passes", "bound_ns",
              "bandwidth_fraction"};
  auto get = [&](const std::string& kind, const std::string& solver, const std::string& library,
                 const std::string& problem, long n) -> const Measured* {
    auto it = m.find(Key{kind, solver, library, problem, n});
    return it == m.end() ? nullptr : &it->second;
  };
  for (const auto& [key, v] : m) {
    const auto& [kind, solver, library, problem, n] = key;
    if (kind == "inverse-mass") {
      t.rows.push_back({"inverse-mass", "inverse-mass", solver, problem, std::to_string(n), csv_number(v.dim),
                        csv_number(v.ns), "1", "NA", "NA", csv_number(v.ns), "NA", "NA", "NA",
                        "NA", "NA"});
      continue;
    }
    if (kind != "step") continue;
    const Measured* fm = get("f", "-", "-", problem, n);
    const Measured* tm = get("triad", "-", "-", problem, n);
    const std::string pair = counterpart(solver);
    const Measured* hw = get("step", pair, "hand-written", problem, n);
    const double f_ns = fm ? fm->ns : NAN;
    const double ns_per_f = v.ns / v.f_per_step;
    double ratio = NAN;
    if (hw) {
      // Implicit steps are Jacobian and LU work, not f: always per step.
      const bool per_step =
          pair == "implicit-euler" || std::abs(hw->f_per_step - v.f_per_step) < 1e-9;
      ratio = per_step ? v.ns / hw->ns : ns_per_f / (hw->ns / hw->f_per_step);
    }
    // The byte model is the hand-written method's (also odeint's, same algorithm); GSL's
    // steppers do other work per step.
    const double passes = library == "gsl" ? 0 : state_passes_per_step(solver);
    const double bw = tm ? tm->bytes_per_second : NAN;
    const double bound = passes > 0 ? passes * 8 * v.dim / bw * 1e9 : NAN;
    t.rows.push_back({solver, pair, library, problem, std::to_string(n), csv_number(v.dim),
                      csv_number(v.ns), csv_number(v.f_per_step), csv_number(f_ns),
                      csv_number(v.ns / (v.f_per_step * f_ns)), csv_number(ns_per_f),
                      csv_number(ratio), csv_number(bw / 1e9), csv_number(passes),
                      csv_number(bound), csv_number(bound / v.ns)});
  }
  return t;
}

std::vector<Figure> performance_figures(const CsvTable& bench) {
  const int c_solver = bench.column("solver"), c_library = bench.column("library"),
            c_problem = bench.column("problem"), c_n = bench.column("n");
  if (c_solver < 0 || c_library < 0 || c_problem < 0 || c_n < 0) return {};
  // gnuplot columns are 1-based.
  const std::string col_solver = std::to_string(c_solver + 1),
                    col_library = std::to_string(c_library + 1),
                    col_problem = std::to_string(c_problem + 1), col_n = std::to_string(c_n + 1),
                    col_ns = std::to_string(bench.column("ns_per_step") + 1),
                    col_fps = std::to_string(bench.column("f_per_step") + 1),
                    col_fns = std::to_string(bench.column("f_ns") + 1),
                    col_bound = std::to_string(bench.column("bound_ns") + 1);
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"euler", "odeint euler"},
      {"midpoint", "GSL rk2"},
      {"rk4", "odeint rk4 and GSL rk4"},
      {"ab2", "odeint adams-bashforth 2"},
      {"velocity-verlet", "odeint velocity-verlet"},
      {"implicit-euler", "odeint rosenbrock4 and GSL rk1imp"}};
  std::vector<Figure> figures;
  for (const auto& [solver, against] : pairs) {
    // Which (solver, library) rows this figure draws.
    std::vector<std::pair<std::string, std::string>> curves;
    for (const auto& row : bench.records()) {
      if (row.text("problem") != "rope-chain") continue;
      const std::string& s = row.text("solver");
      const bool mine = s == solver || (solver == "midpoint" && s == "rk2") ||
                        (solver == "implicit-euler" && (s == "rosenbrock4" || s == "rk1imp"));
      std::pair<std::string, std::string> c{s, row.text("library")};
      if (mine && std::find(curves.begin(), curves.end(), c) == curves.end()) curves.push_back(c);
    }
    if (curves.empty()) continue;
    std::sort(curves.begin(), curves.end(), [](const auto& a, const auto& b) {
      return (a.second != "hand-written") < (b.second != "hand-written") ||
             ((a.second != "hand-written") == (b.second != "hand-written") && a < b);
    });
    auto select = [&](const std::string& s, const std::string& lib, const std::string& y) {
      return "data using (strcol(" + col_problem + ") eq 'rope-chain' && strcol(" + col_solver +
             ") eq '" + s + "' && strcol(" + col_library + ") eq '" + lib + "' ? $" + col_n +
             " : NaN):(" + y + ")";
    };
    std::string plot = "plot ";
    int k = 0;
    for (const auto& [s, lib] : curves) {
      const std::string dash = lib == "hand-written" ? "" : (lib == "odeint" ? " dt 2" : " dt 4");
      plot += std::string(k ? ", \\\n     " : "") + select(s, lib, "$" + col_ns) +
              " with linespoints lw 2 pt " + std::to_string(5 + 2 * k) + " ps 1.3" + dash +
              " title '" + s + " (" + lib + ")'";
      ++k;
    }
    plot += ", \\\n     " + select(solver, "hand-written", "$" + col_fps + " * $" + col_fns) +
            " with lines lw 1.5 lc rgb '#888888' title 'f-evaluations alone (" + solver + " count)'";
    if (state_passes_per_step(solver) > 0)
      plot += ", \\\n     " + select(solver, "hand-written", "$" + col_bound) +
              " with lines lw 2 dt 3 lc rgb 'black' title 'bandwidth bound (" +
              format_number(state_passes_per_step(solver)) + " state passes at triad speed)'";
    Figure f;
    f.name = "performance-" + solver;
    f.table = bench.name;
    f.title = "Step time on rope-chain: " + solver + " vs " + against;
    f.caption =
        "CPU time of one step (median of the repetitions) against the number of masses n "
        "(state dimension 4n), log-log; all libraries call the same System::f on the same "
        "Eigen state. The grey line is the f-evaluations the hand-written step needs, timed "
        "alone; " +
        std::string(state_passes_per_step(solver) > 0
                        ? "the dotted black line is the time to move the method's state arrays "
                          "at the triad bandwidth of this machine, a floor for large n."
                        : "the implicit pairs stop at n = 100 because the libraries' Jacobian "
                          "and LU are dense (implicit-euler's is sparse).");
    f.script = "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\n"
               "set xlabel 'rope-chain masses n'\nset ylabel 'time per step (ns, CPU)'\n"
               "set key outside right top box opaque font ',10'\n" + plot;
    figures.push_back(f);
  }
  return figures;
}

}  // namespace solverlab
