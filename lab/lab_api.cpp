// The lab page's entry points (lab/page/lab.js calls them through Emscripten's cwrap): the
// registries as JSON, and one run of scene x solver x dt x T by the suite's own simulation
// loop (experiments/simulation.h) with `solverlab run`'s options, so that a final state in the
// page is the one `solverlab run` prints (tests/lab_browser_test.cpp compares them).
// Strings returned stay valid until the next call of the same function.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "experiments/metrics/stability_theory.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/json.h"

namespace solverlab {
namespace {

std::vector<std::string> split_settings(const std::string& text) {  // "a=1;b=2"
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(';', start);
    if (end == std::string::npos) end = text.size();
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string json_array(const std::vector<std::string>& items) {  // of JSON values
  std::string s = "[";
  for (const auto& i : items) s += (s.size() > 1 ? "," : "") + i;
  return s + "]";
}

std::string parameter_json(const Parameter& p) {
  std::vector<std::string> choices;
  for (const auto& c : p.choices) choices.push_back(json_string(c));
  JsonObject o;
  o.text("name", p.name).number("value", p.value).text("text", p.text()).number("min", p.min)
      .number("max", p.max).boolean("min_open", p.min_open).boolean("max_open", p.max_open)
      .boolean("integer", p.integer).raw("choices", json_array(choices)).text("unit", p.unit)
      .text("help", p.help).text("range", p.range());
  return o.str();
}

// A floor: a contact plane whose normal points up (the panel draws it as a line at its height).
bool has_floor(const Problem& problem) {
  for (const auto& plane : problem.contact_planes())
    if (plane.normal.x == 0 && plane.normal.y > 0) return true;
  return false;
}

std::string scene_json(const ProblemEntry& e) {
  const Parameters defaults = e.parameters();
  const auto problem = e.make(defaults);
  std::vector<std::string> parameters, components;
  for (const auto& p : defaults.all()) parameters.push_back(parameter_json(p));
  for (const auto& c : problem->component_names()) components.push_back(json_string(c));
  const auto period = problem->period();
  JsonObject o;
  o.text("name", e.name).text("summary", e.summary).raw("parameters", json_array(parameters))
      .raw("components", json_array(components)).integer("positions", problem->position_count())
      .boolean("has_energy", problem->has_energy()).boolean("has_exact", problem->has_exact())
      .boolean("anchored", problem->anchor().has_value()).boolean("floor", has_floor(*problem))
      .text("force_type", std::string(force_type_name(force_type(*problem))))
      .text("time_unit", problem->time_unit()).text("notes", problem->notes())
      .number("period", period ? std::optional<double>(period->value) : std::nullopt);
  return o.str();
}

// The solver's stability limit on oscillations, omega dt along the imaginary axis, as its
// theory gives it (experiments/metrics/stability_theory.h: from R(z), rho - z sigma, or the
// step matrix's trace), on the harmonic oscillator where that axis is exact.
std::string limit_json(const std::string& solver) {
  const auto limit = theory_limit(solver, "harmonic", {});
  if (!limit) return "null";
  JsonObject o;
  o.raw("value", std::isinf(limit->value) ? "\"infinity\"" : json_number(limit->value))
      .text("source", limit->source);
  return o.str();
}

std::string solver_json(const SolverEntry& e) {
  const auto solver = e.make(e.options());
  const SolverProperties& p = e.properties;
  JsonObject o;
  o.text("name", e.name).text("summary", e.summary).text("family", e.family)
      .integer("order", solver->order())
      .number("f_evals", solver->f_evals_per_step() ? std::optional<double>(*solver->f_evals_per_step()) : std::nullopt)
      .boolean("mechanical", p.needs_mechanical)
      .boolean("position_only", p.needs_position_only_forces)
      .boolean("adaptive", solver->is_adaptive()).text("properties", property_words(p))
      .boolean("implicit", p.implicit).boolean("symplectic", p.symplectic)
      .boolean("time_reversible", p.time_reversible).boolean("a_stable", p.a_stable)
      .integer("steps", p.steps).boolean("reference", p.truth == TruthRole::reference)
      .raw("limit", solver->is_adaptive() ? "null" : limit_json(e.name));
  return o.str();
}

std::string catalog_text, run_text;
std::vector<double> frames;  // the last run's rows: t, state, [energy], [exact state]

}  // namespace
}  // namespace solverlab

using namespace solverlab;

extern "C" {

// {"scenes": [...], "solvers": [...]}: every registered scene with its parameters (names,
// defaults, ranges, units) and every solver of this build with its declared properties.
const char* lab_catalog() {
  try {
    std::vector<std::string> scenes, solvers;
    for (const auto& e : problem_registry()) scenes.push_back(scene_json(e));
    for (const auto& e : solver_registry()) solvers.push_back(solver_json(e));
    catalog_text = "{\"scenes\":" + json_array(scenes) + ",\"solvers\":" + json_array(solvers) + "}";
  } catch (const std::exception& e) {
    catalog_text = "{\"error\":" + json_string(e.what()) + "}";
  }
  return catalog_text.c_str();
}

// One run, as `solverlab run SCENE --set k=v ... --solver SOLVER --dt DT --t-end T_END`
// (with --last-step shorten when T_END is not a whole number of steps). At most
// `max_frames` + 1 rows are kept for the page (every k-th step, the first and the last);
// lab_frames() returns them. An adaptive solver (the in-browser reference) takes DT as its
// output interval. Returns JSON: the final state (every digit), the counts, the failure if
// any, and the row layout; {"error": "..."} for bad settings (the message `run` would print).
const char* lab_run(const char* scene, const char* settings, const char* solver_spec, double dt,
                    double t_end, int max_frames) {
  frames.clear();
  try {
    auto problem = make_problem(scene, split_settings(settings));
    auto solver = make_solver(solver_spec);
    check_fits(*solver, *problem);
    RunOptions options;
    options.dt = dt;
    options.t_end = t_end;
    const double whole = t_end / dt;
    options.shorten_last_step = solver->is_adaptive() || std::abs(whole - std::round(whole)) > 1e-9 * whole;
    const long n = step_count(options);
    const long every = std::max(1L, (n + std::max(1, max_frames) - 1) / std::max(1, max_frames));
    const bool energy = problem->has_energy(), exact = problem->has_exact();
    const int dim = problem->dim();
    const int width = 1 + dim + (energy ? 1 : 0) + (exact ? dim : 0);
    State truth(dim);
    long last_row = -1;
    auto add_row = [&](long i, double t, const State& s) {
      frames.push_back(t);
      frames.insert(frames.end(), s.data(), s.data() + dim);
      if (energy) frames.push_back(problem->energy(s));
      if (exact) {
        problem->exact(t, truth);
        frames.insert(frames.end(), truth.data(), truth.data() + dim);
      }
      last_row = i;
    };
    const bool adaptive = solver->is_adaptive();
    RunResult r = simulate(*problem, *solver, options, [&](long i, double t, const State& s) {
      if (adaptive || i % every == 0 || i == n) add_row(i, t, s);
    });
    if (r.failed && (frames.empty() || frames[frames.size() - width] != r.t_final))
      add_row(last_row + 1, r.t_final, r.final_state);
    std::vector<double> final_state(r.final_state.data(), r.final_state.data() + r.final_state.size());
    const State s0 = problem->initial_state();
    JsonObject o;
    o.text("solver", solver->spec()).integer("steps", r.steps).integer("f_evals", r.f_evals)
        .boolean("failed", r.failed).text("failure", r.failure).number("failure_time", r.failure_time)
        .number("t_final", r.t_final).numbers("final_state", final_state)
        .integer("width", width).integer("rows", long(frames.size() / width)).integer("dim", dim)
        .boolean("has_energy", energy).boolean("has_exact", exact)
        .number("energy_scale", energy ? std::optional<double>(problem->energy_scale(s0)) : std::nullopt)
        .number("omega_max", problem->highest_frequency())
        .boolean("shortened", options.shorten_last_step && !adaptive);
    run_text = o.str();
  } catch (const std::exception& e) {
    frames.clear();
    run_text = "{\"error\":" + json_string(e.what()) + "}";
  }
  return run_text.c_str();
}

const double* lab_frames() { return frames.data(); }

// Seconds per step of SOLVER on SCENE at step DT over [0, T_END]: the median over `repeats`
// runs of the simulation loop with no observer, each with a fresh solver, divided by the
// steps; exactly what `solverlab score --repeat N` times natively (experiments/metrics/
// score.cpp), so that docs/performance.md sets the two side by side. NaN on bad settings.
double lab_step_seconds(const char* scene, const char* settings, const char* solver_spec, double dt,
                        double t_end, int repeats) {
  try {
    auto problem = make_problem(scene, split_settings(settings));
    RunOptions options;
    options.dt = dt;
    options.t_end = t_end;
    std::vector<double> seconds;
    long steps = 0;
    for (int r = 0; r < repeats; ++r) {
      auto solver = make_solver(solver_spec);
      const auto start = std::chrono::steady_clock::now();
      steps = simulate(*problem, *solver, options).steps;
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    const size_t m = seconds.size() / 2;
    const double median = seconds.size() % 2 ? seconds[m] : (seconds[m - 1] + seconds[m]) / 2;
    return median / double(steps);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // extern "C"
