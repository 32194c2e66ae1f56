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

#include "solvers/registry.h"
#include "support/csv.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

double state_passes_per_step(const std::string& solver) {
  // The hand-written method's own model (SolverProperties::state_passes, counted in its
  // file); a library stepper paired under another name has none.
  for (const auto& e : solver_registry())
    if (e.name == solver) return e.properties.state_passes;
  return 0;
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

// Whether the registered solver of that name declares itself implicit (false when none).
bool implicit(const std::string& solver) {
  for (const auto& e : solver_registry())
    if (e.name == solver) return e.properties.implicit;
  return false;
}

// "odeint", "GSL", "SUNDIALS": a library as a caption names it.
std::string library_label(const std::string& library) {
  if (library == "gsl") return "GSL";
  if (library == "sundials") return "SUNDIALS";
  return library;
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

  // key (kind, solver, library, problem, n) -> median (or the single run). The solver is
  // the stepper's own name: the library field's "library:stepper" when it has one, else
  // the name field, which is also the hand-written solver it is paired with.
  using Key = std::tuple<std::string, std::string, std::string, std::string, long>;
  std::map<Key, Measured> m;
  std::map<std::string, std::string> pair_of;  // stepper -> its hand-written pair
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
    std::string stepper = f[1], library = f[2];
    if (const auto colon = library.find(':'); colon != std::string::npos)
      stepper = library.substr(colon + 1), library.resize(colon);
    if (f[0] == "step") pair_of[stepper] = f[1];
    const Key key{f[0], stepper, library, f[3], std::stol(f[4])};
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
    const std::string pair = pair_of.count(solver) ? pair_of.at(solver) : solver;
    const Measured* hw = get("step", pair, "hand-written", problem, n);
    const double f_ns = fm ? fm->ns : NAN;
    const double ns_per_f = v.ns / v.f_per_step;
    double ratio = NAN;
    if (hw) {
      // Implicit steps are Jacobian and LU work, not f: always per step.
      const bool per_step = implicit(pair) || std::abs(hw->f_per_step - v.f_per_step) < 1e-9;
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

// A bench row's stepper as the registry names it ("odeint-rk4" for rk4 of library odeint),
// for its look; "" when it is not registered.
static std::string registered_name(const std::string& solver, const std::string& library) {
  const std::string name = library == "hand-written" ? solver : library + "-" + solver;
  for (const auto& e : solver_registry())
    if (e.name == name) return name;
  return "";
}

std::vector<Figure> performance_figures(const CsvTable& bench) {
  for (const char* column : {"solver", "library", "problem", "n", "pair", "ns_per_step", "f_per_step", "f_ns"})
    if (bench.column(column) < 0) return {};
  // One figure per hand-written solver that a library stepper is paired with (the table's
  // pair column, from the benchmark's names), in registry order.
  // The scene the benchmarks time (benchmarks/ choose it; its first row names it).
  if (bench.rows.empty()) return {};
  const std::string scene = bench.row(0).text("problem");
  std::vector<std::string> paired;
  for (const auto& e : solver_registry())
    for (const auto& row : bench.records())
      if (row.text("pair") == e.name && row.text("library") != "hand-written" && row.text("problem") == scene) {
        paired.push_back(e.name);
        break;
      }
  std::vector<Figure> figures;
  for (const auto& solver : paired) {
    // Which (solver, library) rows this figure draws.
    std::vector<std::pair<std::string, std::string>> curves;
    for (const auto& row : bench.records()) {
      if (row.text("problem") != scene) continue;
      const std::string& s = row.text("solver");
      const bool mine = row.text("pair") == solver;
      std::pair<std::string, std::string> c{s, row.text("library")};
      if (mine && std::find(curves.begin(), curves.end(), c) == curves.end()) curves.push_back(c);
    }
    if (curves.empty()) continue;
    std::sort(curves.begin(), curves.end(), [](const auto& a, const auto& b) {
      return (a.second != "hand-written") < (b.second != "hand-written") ||
             ((a.second != "hand-written") == (b.second != "hand-written") && a < b);
    });
    Panel p;
    p.x = {.label = scene + " size n", .scale = Scale::log};
    p.y = {.label = "time per step (ns, CPU)", .scale = Scale::log};
    int k = 0;
    for (const auto& [s, lib] : curves) {
      const std::string name = registered_name(s, lib);
      Look look = name.empty() ? slot_look(k) : solver_look(name);
      look.width = 2, look.point_size = 1.3;
      p.series.push_back({.title = s + " (" + lib + ")", .mark = Mark::line_and_points, .look = look,
                          .where = {{"problem", scene}, {"solver", s}, {"library", lib}}, .x = "n", .y = "ns_per_step"});
      ++k;
    }
    // The f-evaluations of the hand-written step, timed alone: f_per_step f_ns at each n.
    Series f_alone{.title = "f-evaluations alone (" + solver + " count)", .look = reference_look()};
    f_alone.look.dash = 1;
    for (const auto& r : bench.records())
      if (r.text("problem") == scene && r.text("solver") == solver && r.text("library") == "hand-written")
        f_alone.points.push_back({r.number("n"), r.number("f_per_step") * r.number("f_ns")});
    p.series.push_back(f_alone);
    if (state_passes_per_step(solver) > 0 && bench.column("bound_ns") >= 0) {
      Look bound = highlight_look();
      bound.width = 2, bound.dash = 3;
      p.series.push_back({.title = "bandwidth bound (" + format_number(state_passes_per_step(solver)) +
                                   " state passes at triad speed)",
                          .look = bound, .where = {{"problem", scene}, {"solver", solver}, {"library", "hand-written"}},
                          .x = "n", .y = "bound_ns"});
    }
    std::vector<std::string> libraries;  // "odeint rk4", "GSL rk4": the compared steppers
    for (const auto& [s, lib] : curves)
      if (lib != "hand-written") libraries.push_back(library_label(lib) + " " + s);
    const std::string against = join_words(libraries);
    Figure f;
    f.name = "performance-" + solver;
    f.table = bench.name;
    f.title = "Step time on " + scene + ": " + solver + " vs " + against;
    f.caption =
        "CPU time of one step (median of the repetitions) against the size n of " + scene +
        " (the table's dim column is its state dimension), log-log; all libraries call the same System::f on the same "
        "Eigen state. The grey line is the f-evaluations the hand-written step needs, timed "
        "alone; " +
        std::string(state_passes_per_step(solver) > 0
                        ? "the dotted black line is the time to move the method's state arrays "
                          "at the triad bandwidth of this machine, a floor for large n."
                        : "the implicit pairs stop at n = 100 because the libraries' Jacobian "
                          "and LU are dense (" + solver + "'s is sparse).");
    f.panels = {p};
    figures.push_back(f);
  }
  return figures;
}

}  // namespace solverlab
