#include "experiments/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "experiments/case_helpers.h"
#include "experiments/grid_size.h"
#include "experiments/lab_link.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

namespace {

constexpr int trail_samples = 24;               // a single point's trail: its last 6 frames
// A frame's grid: a cell's width, a plot's height where the scales are free, the panel's
// two-line title and tics above and below the plot, the figure's title band.
constexpr int cell_width_px = 330, plot_px = 240, panel_chrome_px = 90, title_band_px = 50;
constexpr double blow_up_energy_error = 1e6;    // a run stops there (RunOptions)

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
  // Numbers first, texts last: a text with a comma (a label, a failure) is quoted in the CSV,
  // and a reader that splits quoted fields at commas still reads the numbers right.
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

// A step of 1, 2 or 5 times a power of ten giving at most 5 tics over `span`: in a small panel
// more tic labels run into each other ("-0.4-0.2").
double tic_step(double span) {
  const double raw = span / 5, decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

// The window every panel shows: the exact solution's extent and that of every run that did
// not stop (a blown-up run's last finite state would hide the rest), padded by 5%.
std::pair<Axis, Axis> window(const CsvTable& t) {
  Extent w;
  std::map<std::string, bool> stopped;
  for (const auto& r : t.records())
    if (!r.text("failure").empty()) stopped[r.text("panel")] = true;
  for (const auto& r : t.records()) {
    const double x = r.number("x"), y = r.number("y");
    if (std::isfinite(x) && std::isfinite(y) && !stopped[r.text("panel")]) w.add(x, y);
  }
  if (w.empty()) w.add(-1, -1), w.add(1, 1);
  Axis axes[2];
  for (int k = 0; k < 2; ++k) {
    const double pad = 0.05 * (w.hi[k] - w.lo[k]) + 1e-3;
    axes[k].min = std::stod(format_significant(w.lo[k] - pad, 3));
    axes[k].max = std::stod(format_significant(w.hi[k] + pad, 3));
    axes[k].tic_step = tic_step(*axes[k].max - *axes[k].min);
  }
  return {axes[0], axes[1]};
}

}  // namespace

Figure animation_figure(const Animation& a, const CsvTable& t) {
  const auto problem = make_problem(a.problem, a.settings);
  const int sub = samples_per_frame(*problem);
  const bool in_space = points_in_space(*problem), trail = sub > 1;
  // Per panel and sample, from the rows of the first point.
  std::map<std::pair<long, long>, PanelState> state;
  // The rows (counted from 0 after the header) of each panel and sample: a trail is the rows
  // of its panel from one sample's first to another's last.
  std::map<std::pair<long, long>, std::pair<size_t, size_t>> lines;
  bool has_exact = false;
  for (size_t row = 0; row < t.rows.size(); ++row) {
    const CsvRecord r = t.row(row);
    const long panel = std::lround(r.number("panel")), sample = std::lround(r.number("sample"));
    auto [it, fresh] = lines.try_emplace({panel, sample}, row, row);
    it->second.second = row;
    has_exact = has_exact || panel == 0;
    if (panel == 0 || r.text("point") != "0") continue;
    state[{panel, sample}] = {r.number("t"), r.text("energy_error"), r.text("failure"), r.text("failure_time")};
  }
  const auto names = problem->component_names();
  const std::string x_label = in_space ? "x" : names.at(0), y_label = in_space ? "y" : names.at(1);
  const std::string title = (!a.title.empty() ? a.title : a.problem + ", dt = " + format_significant(a.dt, 4)) +
                            " (" + y_label + " against " + x_label + ")";
  // No axis labels (in small panels they run into the neighbours): the title names the axes.
  const auto [x_axis, y_axis] = window(t);
  const std::string energy_words = problem->has_energy() ? "ΔE/|E0| = " : "";
  Look grey = reference_look();
  grey.width = 3;
  grey.dash = 1;
  Figure fig;
  for (int f = 0; f < a.frames; ++f) {
    const long k = long(f) * sub;
    std::vector<Panel> frame;
    for (size_t i = 1; i <= a.panels.size(); ++i) {
      const auto it = state.find({long(i), k});
      const PanelState ps = it == state.end() ? PanelState{} : it->second;
      const std::string panel = std::to_string(i);
      Panel p{.title = a.panels[i - 1].label + "\n" +
                       (ps.failure.empty() ? "t = " + format_fixed(ps.t, 2) + "   " +
                                                 (energy_words.empty() ? "" : energy_words + energy_error_text(parse_number(ps.energy_error).value_or(NAN)))
                                           : "stopped at t = " + csv_significant(ps.failure_time, 3)),
              .x = x_axis, .y = y_axis, .equal_aspect = in_space, .key = KeyPlace::none};
      for (const auto& plane : problem->contact_planes())  // a floor (a horizontal plane): a solid line
        if (plane.normal.x == 0) p.lines.push_back({.at = plane.point.y, .look = highlight_look(), .dashed = false});
      if (has_exact)
        p.series.push_back({.title = "exact", .look = grey, .where = {{"panel", "0"}}, .x = "x", .y = "y"});
      Look mine = solver_look(a.panels[i - 1].solver);
      mine.dash = 1;
      mine.width = 2;
      const long from = std::max(0L, k - trail_samples);
      const auto first = lines.find({long(i), from}), now = lines.find({long(i), k});
      if (trail && first != lines.end() && now != lines.end())
        p.series.push_back({.title = "trail", .look = mine, .where = {{"panel", panel}}, .x = "x", .y = "y",
                            .rows = std::array<size_t, 2>{first->second.first, now->second.second}});
      Look point = mine;
      point.point = 7;
      point.point_size = trail ? 1.6 : 0.9;
      p.series.push_back({.title = a.panels[i - 1].label, .mark = Mark::line_and_points, .look = point,
                          .where = {{"panel", panel}, {"sample", std::to_string(k)}}, .x = "x", .y = "y"});
      frame.push_back(std::move(p));
    }
    fig.frames.push_back(std::move(frame));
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
  fig.delay = a.delay;
  fig.columns = a.columns;
  fig.width = 20 + cell_width_px * a.columns;
  const int rows = int((a.panels.size() + size_t(a.columns) - 1) / size_t(a.columns));
  const Panel sized{.x = x_axis, .y = y_axis, .equal_aspect = in_space};
  fig.height = title_band_px + rows * grid_cell_height(sized, cell_width_px, plot_px, panel_chrome_px);
  std::vector<std::string> solvers;
  for (const auto& pn : a.panels) solvers.push_back(pn.solver);
  // The lab replays one scene: panels that differ in a setting (contact=event) share the first's.
  fig.lab = lab_link(a.problem, settings_of(a, a.panels.front()), solvers, a.dt, a.t_end);
  return fig;
}

}  // namespace solverlab
