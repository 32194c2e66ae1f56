#include "experiments/metrics/solver_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "experiments/bouncing_ball_helpers.h"
#include "experiments/metrics/energy_trace.h"
#include "experiments/metrics/method_likeness.h"
#include "experiments/metrics/momentum_drift.h"
#include "experiments/metrics/order_check.h"
#include "experiments/metrics/stability_functions.h"
#include "experiments/metrics/stability_theory.h"
#include "experiments/metrics/step_cost.h"
#include "experiments/metrics/step_map.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/allocation_counter.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/json.h"

namespace solverlab {

std::string status_name(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "PASS";
    case CheckStatus::fail: return "FAIL";
    case CheckStatus::observed: return "OBSERVED";
    case CheckStatus::info: return "INFO";
    case CheckStatus::not_measured: return "N/A";
  }
  return "?";
}

bool SolverCheck::passed() const {
  return std::none_of(items.begin(), items.end(), [](const CheckItem& i) { return i.status == CheckStatus::fail; });
}

const CheckItem* SolverCheck::find(const std::string& name) const {
  for (const auto& i : items)
    if (i.name == name) return &i;
  return nullptr;
}

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double rounding = identity_rounding;
constexpr double absent = 1e-9;         // a property measured absent misses by more than this
constexpr double invariant_kept = 1e-10;

std::string sig(double x, int digits = 4) { return format_significant(x, digits); }

CheckItem item(std::string name, CheckStatus status, double measured, std::string measured_text,
               std::string expected_text, std::string detail = "") {
  return {std::move(name), status, measured, std::move(measured_text), std::move(expected_text), std::move(detail)};
}

CheckItem not_measured(std::string name, std::string why) {
  return item(std::move(name), CheckStatus::not_measured, nan, "not measured", "", std::move(why));
}

// A declared property against its measurement: pass/fail when declared, observed/info when not.
CheckStatus judged(bool declared, bool holds) {
  if (declared) return holds ? CheckStatus::pass : CheckStatus::fail;
  return holds ? CheckStatus::observed : CheckStatus::info;
}

// The one-step solvers of y alone, whose step on dahlquist is R(z).
bool steps_y_alone(const Solver& s) { return s.is_one_step() && !s.is_adaptive() && !s.properties().needs_mechanical; }

// ---- order ---------------------------------------------------------------------------

struct OrderScene {
  std::string problem;
  std::vector<std::string> settings;
};

std::vector<OrderScene> order_scenes(const Solver& s) {
  std::vector<OrderScene> scenes = {{"harmonic", {}}, {"forced-oscillator", {}}};
  if (!s.properties().needs_mechanical) scenes.push_back({"dahlquist", {"lambda_re=-0.5", "lambda_im=2"}});
  return scenes;
}

std::string errors_text(const std::vector<double>& errors) {
  std::string text;
  for (double e : errors) text += (text.empty() ? "" : " ") + sig(e, 2);
  return text;
}

// ---- the checks ------------------------------------------------------------------------

void check_orders(const Solver& solver, const std::string& spec, SolverCheck& out) {
  for (const auto& scene : order_scenes(solver)) {
    const std::string name = "order on " + scene.problem;
    OrderCheck c;
    try {
      c = check_order(scene.problem, scene.settings, spec);
    } catch (const UsageError& e) {
      out.items.push_back(not_measured(name, e.what()));
      continue;
    }
    const auto problem = make_problem(scene.problem, scene.settings);
    std::string detail = "fit: least squares of log error on log dt over dt = " + sig(c.dts.front()) + " .. " +
                         sig(c.dts.back()) + " (" + std::to_string(c.dts.size()) + " points, t = 1); errors " +
                         errors_text(c.errors);
    if (problem->forces_depend_on_time()) detail += "; time-dependent forcing";
    out.items.push_back(item(name, c.passed ? CheckStatus::pass : CheckStatus::fail, c.observed_order,
                             sig(c.observed_order), std::to_string(c.declared_order) + " +- " + sig(c.tolerance),
                             detail));
  }
}

void check_f_evals(Solver& solver, SolverCheck& out) {
  const int start = start_up_steps(solver.properties()), counted = 10;
  const auto counts = f_evals_of_each_step(solver, *make_problem("harmonic", {}), 0.01, start + counted);
  if (int(counts.size()) < start + counted) {
    out.items.push_back(not_measured("f-evaluations per step", "a step on harmonic failed"));
    return;
  }
  long least = counts[start], most = counts[start], sum = 0;
  for (int n = start; n < start + counted; ++n) {
    least = std::min(least, counts[n]);
    most = std::max(most, counts[n]);
    sum += counts[n];
  }
  const double per_step = double(sum) / counted;
  const std::string detail = "counted by the harness (System) in each of steps " + std::to_string(start + 1) + ".." +
                             std::to_string(start + counted) + " on harmonic, h = 0.01" +
                             (least == most ? "" : "; from " + std::to_string(least) + " to " + std::to_string(most));
  const auto declared = solver.f_evals_per_step();
  if (solver.properties().iterates_to_convergence) {
    out.items.push_back(item("f-evaluations per step", CheckStatus::info, per_step, sig(per_step),
                             "varies (declared: iterates to convergence)", detail));
    return;
  }
  if (!declared) {
    out.items.push_back(item("f-evaluations per step", CheckStatus::fail, per_step, sig(per_step),
                             "a declared count", "declares neither f_evals_per_step nor iterates_to_convergence; " + detail));
    return;
  }
  const bool holds = least == *declared && most == *declared;
  out.items.push_back(item("f-evaluations per step", holds ? CheckStatus::pass : CheckStatus::fail, per_step,
                           sig(per_step), std::to_string(*declared) + " in every step", detail));
}

// R(z), A-stability and the two axis limits, with what the measured R is like.
void check_stability_function(const Solver& solver, const std::string& spec, bool quick, SolverCheck& out) {
  const auto& p = solver.properties();
  if (!steps_y_alone(solver)) {
    const std::string why = "not a one-step solver of y alone (multistep, partitioned or adaptive): one step on "
                            "dahlquist is not R(z)";
    if (p.stability_function)
      out.items.push_back(item("R(z) against one step on dahlquist", CheckStatus::fail, nan, "not measurable",
                               "a one-step solver", "declares R(z) but is " + why));
    else
      out.items.push_back(not_measured("R(z) against one step on dahlquist", why));
    if (p.a_stable)
      out.items.push_back(item("A-stable", CheckStatus::fail, nan, "not measurable", "|R| <= 1 on Re z <= 0",
                               "declares A-stability without a one-step R(z) to measure it by"));
    return;
  }
  const auto zs = comparison_points();
  std::vector<std::optional<Complex>> measured;
  for (const auto z : zs) measured.push_back(one_step_factor(spec, z));
  std::optional<RationalFunction> declared;
  if (p.stability_function) declared = p.stability_function(solver.options());

  if (declared) {
    double worst = 0;
    for (size_t i = 0; i < zs.size(); ++i)
      worst = std::max(worst, measured[i] ? relative_miss(*measured[i], (*declared)(zs[i]))
                                          : std::numeric_limits<double>::infinity());
    out.items.push_back(item("R(z) against one step on dahlquist", worst <= rounding ? CheckStatus::pass : CheckStatus::fail,
                             worst, "max |step - R| / max(1, |R|) = " + sig(worst, 2), "<= 1e-12",
                             "declared R(z) = " + stability_function_text(*declared) + "; h = 1 at " +
                                 std::to_string(zs.size()) + " points to |z| = 5"));
  }
  if (const auto c = measured_taylor_coefficients(spec)) {
    std::string text;
    for (size_t k = 0; k < c->size(); ++k) text += (k ? " " : "") + sig((*c)[k], 6);
    out.items.push_back(item("R(z) Taylor coefficients", CheckStatus::info, nan, text, "e^z: 1/k!",
                             "from 32 steps on dahlquist at |z| = 1/2 (discrete Cauchy integral)"));
  }
  std::string formula;
  const auto same = same_stability_function(out.solver.substr(0, out.solver.find(':')), zs, measured, formula);
  if (!same.empty())
    out.behaves_like.push_back("on linear problems this is " + possessive_names(same) + " R(z) = " + formula +
                               " (one step on dahlquist equals it to 1e-12 at " + std::to_string(zs.size()) + " points)");

  // A-stability from the code: |one step| on the left half-plane.
  const double largest = largest_left_modulus([&](Complex z) { return one_step_factor(spec, z); }, quick ? 1.6 : 0.4);
  const bool a_stable = largest <= 1 + rounding;
  out.items.push_back(item("A-stable", judged(p.a_stable, a_stable), largest, "max |R| on Re z < 0 = " + sig(largest),
                           p.a_stable ? "<= 1 (declared A-stable)" : "not declared",
                           std::string("one step on dahlquist over Re z in [-30, 0), Im z in [-30, 30]") +
                               (a_stable && !p.a_stable ? "; behaves as A-stable though not declared so" : "")));

  // The axis limits: measured from the code, against the closed form when declared.
  const double r_max = quick ? 10 : 20, resolution = quick ? 0.02 : 0.01;
  for (const auto& [axis, direction] : {std::pair<std::string, Complex>{"real", -1.0}, {"imaginary", Complex(0, 1)}}) {
    const double m = stability_extent(spec, direction, r_max, resolution);
    const std::string name = axis + "-axis stability limit";
    const std::string m_text = m >= r_max ? ">= " + sig(r_max) : sig(m, 6);
    const std::string detail = "largest s with |R(s d)| <= 1 on (0, s], d = " + std::string(axis == "real" ? "-1" : "i") +
                               ", measured on a grid of " + sig(resolution) + " refined to 1e-6, up to " + sig(r_max);
    if (!declared) {
      out.items.push_back(item(name, CheckStatus::info, m, m_text, "no declared R(z)", detail));
      continue;
    }
    const double t = ray_extent(*declared, direction);
    const bool agree = (t >= r_max && m >= r_max) || std::abs(m - t) <= 1e-5;
    out.items.push_back(item(name, agree ? CheckStatus::pass : CheckStatus::fail, m, m_text,
                             std::isinf(t) ? "no limit (from R(z))" : sig(t, 6) + " (from R(z))", detail));
  }
}

void check_step_map(const Solver& solver, const std::string& spec, SolverCheck& out) {
  const auto& p = solver.properties();
  double worst = 0, at_03 = nan;
  std::string trace_text;
  double trace_worst = 0;
  for (const double h : {0.1, 0.3, 0.7}) {
    const auto m = step_matrix(spec, h);
    if (!m) {
      out.items.push_back(not_measured("symplectic", "a step on harmonic failed at h = " + sig(h)));
      return;
    }
    const double miss = std::abs(m->determinant() - 1);
    worst = std::max(worst, miss);
    if (h == 0.3) at_03 = miss;
    if (!p.oscillator_trace.empty())
      trace_worst = std::max(trace_worst, std::abs(m->trace() - p.oscillator_trace(h).real()));
  }
  const bool area = p.symplectic ? worst <= rounding : at_03 <= absent;
  out.items.push_back(item("symplectic", judged(p.symplectic, area), p.symplectic ? worst : at_03,
                           "|det M - 1| = " + sig(p.symplectic ? worst : at_03, 2),
                           p.symplectic ? "<= 1e-12 (declared symplectic)" : "not declared",
                           std::string("step matrix M on harmonic (omega = 1) at ") +
                               (p.symplectic ? "h = 0.1, 0.3, 0.7" : "h = 0.3") +
                               (area && !p.symplectic ? "; behaves as symplectic though not declared so" : "")));
  if (!p.oscillator_trace.empty())
    out.items.push_back(item("step-matrix trace", trace_worst <= rounding ? CheckStatus::pass : CheckStatus::fail,
                             trace_worst, "max |tr M - T(omega h)| = " + sig(trace_worst, 2), "<= 1e-12",
                             "declared T = " + polynomial_text(p.oscillator_trace) + " in omega h"));
  const auto miss = reversal_miss(spec, 0.8, -0.6, 0.3);
  if (!miss) {
    out.items.push_back(not_measured("time-reversible", "no step of -h"));
  } else {
    const bool back = p.time_reversible ? *miss <= rounding : *miss <= absent;
    out.items.push_back(item("time-reversible", judged(p.time_reversible, back), *miss,
                             "step(h), step(-h) misses by " + sig(*miss, 2),
                             p.time_reversible ? "<= 1e-12 (declared)" : "not declared",
                             std::string("harmonic from (0.8, -0.6), h = 0.3") +
                                 (back && !p.time_reversible ? "; behaves as time-reversible though not declared so" : "")));
  }
  if (p.steps != 1 || !p.needs_mechanical) return;  // a first-order one is compared by R(z)
  const auto m3 = step_matrix(spec, 0.3), m7 = step_matrix(spec, 0.7);
  const auto same = same_step_matrix(out.solver.substr(0, out.solver.find(':')), *m3, *m7);
  if (!same.empty())
    out.behaves_like.push_back("on linear problems this is " + possessive_names(same) +
                               " step: its step matrix on harmonic equals it to 1e-12 at h = 0.3 and 0.7");
}

void check_momentum(const Solver& solver, const std::string& spec, SolverCheck& out) {
  const std::vector<std::string> chain = {"pinned=false", "gravity=0", "masses=5", "stiffness=1", "damping=0", "spin=1"};
  const double dt = 0.01;
  MomentumDrift d;
  try {
    d = momentum_drift(spec, chain, dt, std::round(2 * std::numbers::pi / dt) * dt);
  } catch (const UsageError& e) {
    out.items.push_back(not_measured("linear momentum", e.what()));
    return;
  }
  const std::string detail = "free spinning chain (rope-chain pinned=false, 5 masses, spin 1), one turn at dt = 0.01; "
                             "largest drift over every step, relative";
  if (d.failed) {
    out.items.push_back(item("linear momentum", CheckStatus::fail, nan, "the run failed", "kept to 1e-10", detail));
    return;
  }
  out.items.push_back(item("linear momentum", d.linear <= invariant_kept ? CheckStatus::pass : CheckStatus::fail, d.linear,
                           sig(d.linear, 2), "<= 1e-10 (every Runge-Kutta, multistep and splitting method)", detail));
  const bool symplectic = solver.properties().symplectic;
  // An implicit step is solved to a tolerance (1e-10 at most here): it keeps the invariant
  // to that tolerance per step.
  const double steps = std::round(2 * std::numbers::pi / dt);
  const double bound = solver.properties().implicit ? invariant_kept * steps : invariant_kept;
  const bool kept = d.angular <= bound;
  // Undeclared, only a drift at rounding level (628 steps x 1e-16) says the invariant is kept
  // by the method and not merely small at this dt (gsl-rk4: 8e-12).
  const bool kept_to_rounding = d.angular <= 1e-13;
  out.items.push_back(item("angular momentum", symplectic ? (kept ? CheckStatus::pass : CheckStatus::fail)
                                                          : (kept_to_rounding ? CheckStatus::observed : CheckStatus::info),
                           d.angular, sig(d.angular, 2),
                           symplectic ? "<= " + sig(bound, 2) + " (declared symplectic: a quadratic invariant" +
                                            (solver.properties().implicit ? ", to the Newton tolerance per step)" : ")")
                                      : "not declared",
                           detail));
}

void check_energy(const Solver& solver, const std::string& spec, bool quick, SolverCheck& out) {
  auto kepler = make_problem("kepler", {"eccentricity=0.6"});
  const double period = kepler->period()->value, dt = period / 400;
  const int periods = quick ? 50 : 1000;
  EnergyTrace trace;
  try {
    trace = trace_energy(*kepler, spec, dt, periods * period, 10);
  } catch (const UsageError& e) {
    out.items.push_back(not_measured("energy class", e.what()));
    return;
  }
  const Drift d = classify_drift(trace.energy, trace.run.failed);
  const bool symplectic = solver.properties().symplectic;
  const std::string detail = "kepler e = 0.6, 400 steps per period, " + std::to_string(periods) +
                             " periods; fitted drift " + sig(trace.energy.secular_change(), 2) + ", oscillation " +
                             sig(trace.energy.oscillation(), 2) + ", max |e| " + sig(trace.energy.max_abs, 2) +
                             " (BOUNDED: drift <= oscillation, or max |e| <= 1e-10)";
  const bool bounded = d == Drift::bounded;
  out.items.push_back(item("energy class", symplectic ? (bounded ? CheckStatus::pass : CheckStatus::fail)
                                                      : (bounded ? CheckStatus::observed : CheckStatus::info),
                           trace.energy.secular_change(), drift_name(d),
                           symplectic ? "BOUNDED (declared symplectic)" : "not declared",
                           detail + (bounded && !symplectic ? "; bounded at this dt and horizon though not declared symplectic" : "")));
}

void check_allocations(const std::string& spec, SolverCheck& out) {
  const std::string family = find_solver(spec.substr(0, spec.find(':'))).family;
  // The libraries' own steppers are not held to it (tests/step_allocation_test.cpp holds the
  // hand-written ones; GSL's implicit steppers allocate inside their Newton solve).
  const bool library = family == "odeint" || family == "gsl" || family == "sundials";
  if (!AllocationCounter::counting_installed()) {
    out.items.push_back(not_measured("no allocation in the step loop",
                                     "not measured here: this program does not replace operator new (the solverlab "
                                     "program and its test binary do; support/allocation_counter.h)"));
    return;
  }
  long total = 0;
  std::string where;
  for (const auto& [name, settings] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"harmonic", {}}, {"kepler", {}}, {"rope-chain", {}}}) {
    auto problem = make_problem(name, settings);
    auto solver = make_solver(spec);
    if (solver->properties().needs_mechanical && problem->position_count() == 0) continue;
    try {
      check_fits(*solver, *problem);
    } catch (const UsageError&) {
      continue;
    }
    if (allocates_by_design(spec, *problem)) continue;
    const auto n = step_loop_allocations(*solver, *problem, 1e-3);
    if (!n) continue;
    total += *n;
    where += (where.empty() ? "" : ", ") + name + " " + std::to_string(*n);
  }
  out.items.push_back(item("no allocation in the step loop",
                           library ? CheckStatus::info : total == 0 ? CheckStatus::pass : CheckStatus::fail, double(total),
                           std::to_string(total) + " allocations", library ? "not held (a library's stepper)" : "0",
                           "operator new counted over 20 steps after the first, h = 1e-3 (Eigen's own std::malloc is not "
                           "seen): " + where));
}

struct BounceRun {
  RunResult run;
  BounceErrors errors;
};

BounceRun bounce_run(const std::string& spec, const Problem& ball, double dt) {
  auto solver = make_solver(spec);
  RunOptions options;
  options.dt = dt;
  options.t_end = 3;  // impact 5 at 2.58 s (bouncing_ball_helpers.h: t_k)
  BounceRun r;
  r.run = simulate(ball, *solver, options);
  r.errors = bounce_errors(floor_bounces(ball_law(ball), r.run), 0);  // every impact up to T
  return r;
}

// Free fall is a quadratic in t, which every method of order >= 2 integrates exactly, and
// event contacts locate the impact to rounding: the energy after each impact is e^(2k) to
// rounding unless the restart after the contact is wrong (a multistep history carried across
// it). A first-order method errs by O(dt): its error must halve with dt.
void check_bounce(const Solver& solver, const std::string& spec, SolverCheck& out) {
  auto ball = make_problem("bouncing-ball", {"contact=event"});
  try {
    check_fits(solver, *ball);
  } catch (const UsageError& e) {
    out.items.push_back(not_measured("bounce", e.what()));
    return;
  }
  const BounceRun fine = bounce_run(spec, *ball, 1e-3);
  const BounceErrors& e = fine.errors;
  std::string detail = "bouncing-ball contact=event, dt = 1e-3 to t = 3: " + std::to_string(e.impacts) +
                       " impacts; energy after impact k against e^(2k) over the first " + std::to_string(scored_impacts);
  const std::string expected_text = solver.order() >= 2
                                        ? "<= 1e-9 (order >= 2 is exact on free fall: only the restart can err)"
                                        : "O(dt): halves from dt = 2e-3 (ratio 1.7 .. 2.3)";
  if (fine.run.failed || e.impacts < scored_impacts || !e.energy_error) {
    out.items.push_back(item("bounce", CheckStatus::fail, nan,
                             fine.run.failed ? "the run failed: " + fine.run.failure : "too few impacts", expected_text,
                             detail));
    return;
  }
  if (solver.order() >= 2) {
    out.items.push_back(item("bounce", *e.energy_error <= absent ? CheckStatus::pass : CheckStatus::fail, *e.energy_error,
                             "energy ratio error " + sig(*e.energy_error, 2), expected_text, detail));
    return;
  }
  const BounceRun coarse = bounce_run(spec, *ball, 2e-3);
  const double ratio = coarse.errors.energy_error ? *coarse.errors.energy_error / *e.energy_error : nan;
  detail += "; at dt = 2e-3 " + (coarse.errors.energy_error ? sig(*coarse.errors.energy_error, 2) : std::string("none"));
  out.items.push_back(item("bounce", ratio >= 1.7 && ratio <= 2.3 ? CheckStatus::pass : CheckStatus::fail, ratio,
                           "energy ratio error " + sig(*e.energy_error, 2) + ", halving ratio " + sig(ratio, 3),
                           expected_text, detail));
}

// When an order fails, the classic causes its measurements point to.
void explain_orders(const Solver& solver, const std::string& spec, SolverCheck& out) {
  const int declared = solver.order();
  std::vector<std::string> lost, kept;
  for (const auto& i : out.items) {
    if (i.name.rfind("order on ", 0) != 0 || i.status == CheckStatus::not_measured) continue;
    (i.status == CheckStatus::fail ? lost : kept).push_back(i.name.substr(9));
  }
  if (lost.empty()) return;
  const CheckItem* forced = out.find("order on forced-oscillator");
  const bool only_time_dependent = lost.size() == 1 && lost[0] == "forced-oscillator" && !kept.empty();
  if (only_time_dependent) {
    out.behaves_like.push_back(
        "order " + sig(forced->measured, 3) + " on the time-dependent forced-oscillator but " + std::to_string(declared) +
        " on the autonomous scenes: the update formula is right and a stage is evaluated at the wrong time "
        "(f at t instead of t + c_i h, or a time not advanced with the stage)");
    return;
  }
  // Lost on the linear, autonomous scenes too: the formula itself (a weight, a coefficient).
  if (steps_y_alone(solver)) {
    if (const auto c = measured_taylor_coefficients(spec)) {
      double factorial = 1;
      for (int k = 0; k < int(c->size()); ++k) {
        if (k > 0) factorial *= k;
        if (std::abs((*c)[k] - 1 / factorial) > absent) {
          out.behaves_like.push_back(
              "R(z)'s z^" + std::to_string(k) + " coefficient is " + sig((*c)[k], 8) + " where e^z has 1/" +
              std::to_string(long(factorial)) + " (" + sig(1 / factorial, 8) + "): the method is order " +
              std::to_string(k - 1) + " on linear problems; an order condition fails (a weight or a stage "
              "coefficient off: for two stages b1 + b2 = 1 and b2 c2 = 1/2)");
          return;
        }
      }
    }
  }
  if (const auto linear = linear_order_from_step_matrix(spec)) {
    out.behaves_like.push_back(
        "its step matrix on harmonic differs from the exact rotation by O(h^" + sig(*linear + 1, 3) +
        "): order " + sig(*linear, 3) + " on linear problems; classic causes: a velocity update with only the old "
        "acceleration (v2 = v1 + h a1 in place of v1 + (h/2)(a1 + a2)), a position update without its h^2/2 a term, "
        "or a weight off");
  }
}

}  // namespace

SolverCheck check_solver(const std::string& spec, bool quick) {
  auto solver = make_solver(spec);  // UsageError for an unknown solver or option
  SolverCheck out;
  out.solver = solver->spec();
  out.quick = quick;
  const SolverEntry& entry = find_solver(solver->name());
  out.summary = entry.family + ": " + entry.summary + "; declared: order " + std::to_string(solver->order()) + ", " +
                property_words(solver->properties());
  if (solver->is_adaptive()) {
    out.items.push_back(not_measured("every check", "an adaptive solver: its dt is an output interval and its steps "
                                                    "are the library's; the checks measure fixed steps"));
    return out;
  }
  check_orders(*solver, out.solver, out);
  check_f_evals(*solver, out);
  check_stability_function(*solver, out.solver, quick, out);
  check_step_map(*solver, out.solver, out);
  check_momentum(*solver, out.solver, out);
  check_energy(*solver, out.solver, quick, out);
  check_allocations(out.solver, out);
  check_bounce(*solver, out.solver, out);
  explain_orders(*solver, out.solver, out);
  return out;
}

std::string solver_check_text(const SolverCheck& c) {
  std::ostringstream out;
  out << "check " << c.solver << (c.quick ? " (--quick)" : "") << "\n  " << c.summary << "\n\n";
  size_t width = 0;
  for (const auto& i : c.items) width = std::max(width, i.name.size());
  int failed = 0, passed = 0, other = 0;
  for (const auto& i : c.items) {
    const std::string status = status_name(i.status);
    out << "  " << status << std::string(9 - status.size(), ' ') << i.name << std::string(width + 2 - i.name.size(), ' ')
        << "measured " << i.measured_text;
    if (!i.expected_text.empty()) out << "; expected " << i.expected_text;
    out << "\n";
    if (!i.detail.empty()) out << std::string(11, ' ') << i.detail << "\n";
    (i.status == CheckStatus::fail ? failed : i.status == CheckStatus::pass ? passed : other) += 1;
  }
  std::vector<std::string> observed;
  for (const auto& i : c.items)
    if (i.status == CheckStatus::observed) observed.push_back(i.name + ": " + i.measured_text);
  if (!c.behaves_like.empty()) {
    out << "\nIt behaves like:\n";
    for (const auto& b : c.behaves_like) out << "  " << b << "\n";
  }
  if (!observed.empty()) {
    out << "\nObserved but not declared:\n";
    for (const auto& o : observed) out << "  " << o << "\n";
  }
  out << "\n" << (failed ? "FAIL" : "PASS") << ": " << passed << " passed, " << failed << " failed, " << other
      << " not held to a declaration\n";
  return out.str();
}

std::string solver_check_json(const SolverCheck& c) {
  std::string items = "[";
  for (const auto& i : c.items) {
    JsonObject o;
    o.text("check", i.name).text("status", status_name(i.status)).number("measured", i.measured);
    o.text("measured_text", i.measured_text).text("expected", i.expected_text).text("detail", i.detail);
    items += (items.size() > 1 ? "," : "") + o.str();
  }
  items += "]";
  std::string behaves = "[";
  for (const auto& b : c.behaves_like) behaves += (behaves.size() > 1 ? "," : "") + json_string(b);
  behaves += "]";
  JsonObject top;
  top.text("solver", c.solver).text("summary", c.summary).boolean("quick", c.quick).boolean("passed", c.passed());
  top.raw("checks", items).raw("behaves_like", behaves);
  return top.str();
}

}  // namespace solverlab
