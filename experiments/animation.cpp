#include "experiments/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "experiments/case_helpers.h"
#include "experiments/panel_grid.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

namespace {

constexpr int trail_samples = 24;               // a single point's trail: its last 6 frames
constexpr int panel_height = 320;               // pixels per row of panels
constexpr double blow_up_energy_error = 1e6;    // a run stops there (RunOptions)
const std::string grey = "lc rgb '#b0b0b0'";

bool points_in_space(const Problem& p) { return p.position_count() >= 2 && p.position_count() % 2 == 0; }

std::vector<std::string> settings_of(const Animation& a, const AnimationPanel& panel) {
  std::vector<std::string> s = a.settings;
  s.insert(s.end(), panel.settings.begin(), panel.settings.end());
  return s;
}

RunOptions options_of(const Animation& a) {
  RunOptions o;
  o.dt = a.dt;
  o.t_end = a.t_end;
  o.max_rel_energy_error = blow_up_energy_error;
  return o;
}

// The samples: S = samples_per_frame (frames - 1) + 1 of them, sample k at step
// round(k n / (S - 1)) of the run's n.
struct Sampling {
  long steps = 0, samples = 0;
  long step_of(long k) const { return std::lround(double(k) * double(steps) / double(samples - 1)); }
};
Sampling sampling(const Animation& a, const Problem& p) {
  return {step_count(options_of(a)), long(samples_per_frame(p)) * (a.frames - 1) + 1};
}

// The reference energy at t (the exact solution's where there is one) and the scale.
struct EnergyRule {
  bool has = false;
  double e0 = 0, scale = 1;
  double error(const Problem& p, double t, const State& s) const {
    if (!p.has_exact()) return (p.energy(s) - e0) / scale;
    State exact;
    p.exact(t, exact);
    return (p.energy(s) - p.energy(exact)) / scale;
  }
};
EnergyRule energy_rule(const Problem& p) {
  if (!p.has_energy()) return {};
  const State s0 = p.initial_state();
  const double scale = p.energy_scale(s0);
  return {true, p.energy(s0), scale > 0 ? scale : 1.0};
}

void add_rows(std::vector<CsvRow>& rows, size_t panel, const std::string& label, long sample, double t,
              const std::vector<std::pair<double, double>>& points, const std::string& energy_error,
              const std::string& failure, const std::string& failure_time) {
  for (size_t i = 0; i < points.size(); ++i)
    rows.push_back({std::to_string(panel), std::to_string(sample), csv_number(t), std::to_string(i),
                    csv_number(points[i].first), csv_number(points[i].second), energy_error, failure_time, failure,
                    label});
}

std::string solver_names() {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) names.push_back(e.name);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

std::vector<std::pair<double, double>> configuration(const Problem& p, const State& s) {
  std::vector<std::pair<double, double>> points;
  if (points_in_space(p)) {
    if (const auto anchor = p.anchor()) points.emplace_back(anchor->x, anchor->y);
    for (int i = 0; i + 1 < p.position_count(); i += 2) points.emplace_back(s[size_t(i)], s[size_t(i) + 1]);
  } else {
    points.emplace_back(s[0], s.size() > 1 ? s[1] : 0.0);
  }
  return points;
}

int samples_per_frame(const Problem& p) {
  const State s0 = p.initial_state();
  return configuration(p, s0).size() == 1 ? 4 : 1;
}

std::string energy_error_text(double e) {
  if (!std::isfinite(e)) return "n/a";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%+.2e", e);
  return buffer;
}

void validate(const Animation& a, const std::string& command) {
  if (a.panels.empty())
    throw UsageError(command + ": give at least one --solver NAME (repeatable); valid: " + solver_names());
  if (!(a.dt > 0) || !std::isfinite(a.dt))
    throw UsageError(command + ": --dt must be a finite number > 0, got " + format_number(a.dt));
  if (a.frames < min_frames || a.frames > max_frames)
    throw UsageError(command + ": --frames must be an integer from " + std::to_string(min_frames) + " to " +
                     std::to_string(max_frames) + ", got " + std::to_string(a.frames));
  for (const auto& panel : a.panels) {
    auto problem = make_problem(a.problem, settings_of(a, panel));  // unknown problem or setting
    auto solver = make_solver(panel.solver);                       // unknown solver or option
    check_fits(*solver, *problem);
  }
  try {
    step_count(options_of(a));  // T and dt: positive, finite, a whole number of steps
  } catch (const UsageError& e) {  // its advice names `run`'s --last-step, which this has not
    std::string why = e.what();
    why = why.substr(0, why.find("; choose another dt"));
    throw UsageError(command + ": " + why + "; choose dt and --t-end T with T a whole number of steps, or give " +
                     "--periods N (which rounds dt)");
  }
}

CsvRow animation_header() {
  // The columns gnuplot reads first: a text field with a comma (a label, a failure) is quoted,
  // and gnuplot 5.4 splits it (experiment.h, gnuplot_column_is), so the texts come last.
  return {"panel", "sample", "t", "point", "x", "y", "energy_error", "failure_time", "failure", "label"};
}

std::vector<CsvRow> animation_rows(const Animation& a, size_t panel) {
  const AnimationPanel& pn = a.panels.at(panel - 1);
  auto p = make_problem(a.problem, settings_of(a, pn));
  auto solver = make_solver(pn.solver);
  const Sampling smp = sampling(a, *p);
  const EnergyRule energy = energy_rule(*p);
  auto energy_cell = [&](double t, const State& s) {
    return energy.has ? csv_number(energy.error(*p, t, s)) : missing_value;
  };
  std::vector<CsvRow> rows;
  long next = 0;
  const RunResult run = simulate(*p, *solver, options_of(a), [&](long step, double t, const State& s) {
    for (; next < smp.samples && smp.step_of(next) == step; ++next)
      add_rows(rows, panel, pn.label, next, t, configuration(*p, s), energy_cell(t, s), "", missing_value);
  });
  // After a failure: the last finite state, marked, at the remaining samples' times.
  for (; next < smp.samples; ++next) {
    const double t = double(smp.step_of(next)) * a.dt;
    add_rows(rows, panel, pn.label, next, t, configuration(*p, run.final_state), energy_cell(t, run.final_state),
             run.failure.empty() ? "stopped" : run.failure, csv_number(run.failure_time));
  }
  return rows;
}

std::vector<CsvRow> exact_rows(const Animation& a) {
  auto p = make_problem(a.problem, a.settings);
  if (!p->has_exact()) return {};
  const Sampling smp = sampling(a, *p);
  std::vector<CsvRow> rows;
  State s;
  for (long k = 0; k < smp.samples; ++k) {
    const double t = double(smp.step_of(k)) * a.dt;
    p->exact(t, s);
    add_rows(rows, 0, "exact", k, t, configuration(*p, s), missing_value, "", missing_value);
  }
  return rows;
}

CsvTable animation_table(const Animation& a) {
  CsvTable t;
  t.name = a.name;
  t.header = animation_header();
  t.rows = exact_rows(a);
  for (size_t i = 1; i <= a.panels.size(); ++i)
    for (auto& row : animation_rows(a, i)) t.rows.push_back(std::move(row));
  return t;
}

// ---- the figure ------------------------------------------------------------------------

namespace {

// What panel `panel` shows at one sample: its time, energy error and whether it stopped.
struct PanelState {
  double t = 0;
  std::string energy_error, failure, failure_time;
};

struct Extent {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  void add(double x, double y) {
    lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x);
    lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
  }
  bool empty() const { return !(lo[0] <= hi[0]); }
};

// The window every panel shows: the exact solution's extent and that of every run that did
// not stop (a blown-up run's last finite state would hide the rest), padded by 5%.
std::string window(const CsvTable& t) {
  Extent w;
  std::map<std::string, bool> stopped;
  for (const auto& r : t.records())
    if (!r.text("failure").empty()) stopped[r.text("panel")] = true;
  for (const auto& r : t.records()) {
    const double x = r.number("x"), y = r.number("y");
    if (std::isfinite(x) && std::isfinite(y) && !stopped[r.text("panel")]) w.add(x, y);
  }
  if (w.empty()) w.add(-1, -1), w.add(1, 1);
  std::string out;
  for (int k = 0; k < 2; ++k) {
    const double pad = 0.05 * (w.hi[k] - w.lo[k]) + 1e-3;
    out += std::string("set ") + (k ? "y" : "x") + "range [" + format_significant(w.lo[k] - pad, 3) + ":" +
           format_significant(w.hi[k] + pad, 3) + "]\n";
  }
  return out;
}

std::string col(const CsvTable& t, const std::string& name) { return std::to_string(t.column_index(name) + 1); }

}  // namespace

Figure animation_figure(const Animation& a, const CsvTable& t) {
  const auto problem = make_problem(a.problem, a.settings);
  const int sub = samples_per_frame(*problem);
  const bool in_space = points_in_space(*problem), trail = sub > 1;
  const std::string P = col(t, "panel"), S = col(t, "sample"), X = col(t, "x"), Y = col(t, "y");
  // Per panel and sample, from the rows of the first point.
  std::map<std::pair<long, long>, PanelState> state;
  // The rows (data lines, counted from 0 after the header) of each panel and sample, so
  // that a plot reads only its own (`every ::first::last`; the filter stays as well).
  std::map<std::pair<long, long>, std::pair<size_t, size_t>> lines;
  std::map<long, std::pair<size_t, size_t>> panel_lines;
  bool has_exact = false;
  for (size_t row = 0; row < t.rows.size(); ++row) {
    const CsvRecord r = t.row(row);
    const long panel = std::lround(r.number("panel")), sample = std::lround(r.number("sample"));
    auto [it, fresh] = lines.try_emplace({panel, sample}, row, row);
    it->second.second = row;
    auto [jt, first] = panel_lines.try_emplace(panel, row, row);
    jt->second.second = row;
    has_exact = has_exact || panel == 0;
    if (panel == 0 || r.text("point") != "0") continue;
    state[{panel, sample}] = {r.number("t"), r.text("energy_error"), r.text("failure"),
                                                      r.text("failure_time")};
  }
  const auto names = problem->component_names();
  const std::string x_label = in_space ? "x" : names.at(0), y_label = in_space ? "y" : names.at(1);
  const std::string title = (!a.title.empty() ? a.title : a.problem + ", dt = " + format_number(a.dt)) + " (" +
                            y_label + " against " + x_label + ")";
  // No axis labels (in small panels they run into the neighbours): the title names the axes.
  std::string axes = window(t) + (in_space ? "set size ratio -1\n" : "") + "unset xlabel\nunset ylabel\nunset key\n";
  for (const auto& plane : problem->contact_planes())  // a floor at y = 0: gnuplot's x axis line
    if (plane.normal.x == 0 && plane.point.y == 0) axes += "set xzeroaxis lt -1 lw 1\n";
  const std::string energy_words = problem->has_energy() ? "ΔE/|E0| = " : "";
  std::string script = "set encoding utf8\nset datafile columnheaders\n";
  for (int f = 0; f < a.frames; ++f) {
    const long k = long(f) * sub;
    PanelGrid g;
    g.columns = a.columns;
    g.panel_height = panel_height;
    g.axes = axes;
    for (size_t i = 1; i <= a.panels.size(); ++i) {
      const auto it = state.find({long(i), k});
      const PanelState ps = it == state.end() ? PanelState{} : it->second;
      const std::string colour = std::string("lc rgb '") + solver_line(a.panels[i - 1].solver).colour + "'";
      const std::string mine = "$" + P + " == " + std::to_string(i);
      GridPanel p;
      p.title = a.panels[i - 1].label + "\n" +
                (ps.failure.empty() ? "t = " + format_fixed(ps.t, 2) + "   " +
                                          (energy_words.empty() ? "" : energy_words + energy_error_text(parse_number(ps.energy_error).value_or(NAN)))
                                    : "stopped at t = " + csv_significant(ps.failure_time, 3));
      auto every = [&](long from, long to) {
        const auto a_ = lines.find({long(i), from}), b_ = lines.find({long(i), to});
        if (a_ == lines.end() || b_ == lines.end()) return std::string();
        return " every ::" + std::to_string(a_->second.first) + "::" + std::to_string(b_->second.second);
      };
      p.plot = "plot ";
      if (has_exact)
        p.plot += "data every ::" + std::to_string(panel_lines[0].first) + "::" +
                  std::to_string(panel_lines[0].second) + " using " + X + ":($" + P + " == 0 ? $" + Y +
                  " : NaN) with lines lw 3 " + grey + ", \\\n     ";
      const long from = std::max(0L, k - trail_samples);
      if (trail)
        p.plot += "data" + every(from, k) + " using " + X + ":(" + mine + " && $" + S + " >= " + std::to_string(from) +
                  " && $" + S + " <= " + std::to_string(k) + " ? $" + Y + " : NaN) with lines lw 2 " + colour +
                  ", \\\n     ";
      p.plot += "data" + every(k, k) + " using " + X + ":(" + mine + " && $" + S + " == " + std::to_string(k) + " ? $" +
                Y + " : NaN) with linespoints pt 7 ps " + (trail ? "1.6" : "0.9") + " lw 2 " + colour;
      g.panels.push_back(p);
    }
    g.title = title;
    script += "# frame " + std::to_string(f) + "\n" + panel_grid_script(g) + "\n";
  }
  // Measured facts, from the table: each panel's energy error at the last frame, and stops.
  const long last = long(a.frames - 1) * sub;
  std::string at_end, stops;
  for (size_t i = 1; i <= a.panels.size(); ++i) {
    const auto it = state.find({long(i), last});
    if (it == state.end()) continue;
    const PanelState& ps = it->second;
    if (!ps.failure.empty())
      stops += (stops.empty() ? "" : "; ") + a.panels[i - 1].label + " at t = " + csv_significant(ps.failure_time, 3) +
               " (" + ps.failure + ")";
    else if (!energy_words.empty())
      at_end += (at_end.empty() ? "" : "; ") + a.panels[i - 1].label + " " +
                energy_error_text(parse_number(ps.energy_error).value_or(NAN));
  }
  Figure fig;
  fig.name = a.name;
  fig.table = a.name;
  fig.title = title;
  fig.caption =
      "An animation, " + std::to_string(a.frames) + " frames over t = 0 to " + format_significant(a.t_end, 4) +
      ": each panel one solver's " +
      (in_space ? (configuration(*problem, problem->initial_state()).size() > 1 ? "configuration (the points, linked)"
                                                                             : "position (with a trail of its last "
                                                                               "positions)")
                : "phase point (" + x_label + ", " + y_label + ") with a trail") +
      " at the same instant, on the same axes and scale in every panel" +
      (has_exact ? ", over the exact solution in grey" : "") + "; dt = " + format_significant(a.dt, 4) + "." +
      (energy_words.empty() ? ""
                            : " Each panel prints the time and the relative energy error ΔE/|E0| = (E - E*)/|E(0)|, E* the " +
                                  std::string(problem->has_exact() ? "exact solution's energy at that time"
                                                                   : "initial energy") +
                                  "." + (at_end.empty() ? "" : " At the last frame: " + at_end + ".")) +
      (stops.empty() ? "" : " Stopped early (frozen at the last finite state): " + stops + ".");
  fig.script = script;
  fig.animation = true;
  fig.delay = a.delay;
  fig.width = 20 + 330 * a.columns;
  PanelGrid size;
  size.columns = a.columns;
  size.panel_height = panel_height;
  size.panels.resize(a.panels.size());
  fig.height = panel_grid_height(size);
  return fig;
}

}  // namespace solverlab
