#include "reports/key_findings.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/case_helpers.h"
#include "experiments/scene_uses.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/line_fit.h"
#include "support/names.h"

namespace solverlab {

namespace {

const CsvTable* table(const Tables& tables, const std::string& name) {
  const auto t = tables.find(name);
  return t == tables.end() || t->second.rows.empty() ? nullptr : &t->second;
}

std::optional<double> number(const CsvRecord& r, const std::string& column) {
  const auto x = parse_number(r.text(column));
  return x && std::isfinite(*x) ? x : std::nullopt;
}

// 3 significant digits, whole numbers in full (1000 orbits, not 1e+03).
std::string sig(double x) {
  if (x == std::round(x) && std::abs(x) < 1e6) return std::to_string(long(x));
  return format_significant(x, 3);
}

std::string list(const std::vector<std::string>& parts) {  // "a, b, c" (join_words: "a, b and c")
  std::string r;
  for (size_t i = 0; i < parts.size(); ++i) r += (i == 0 ? "" : ", ") + parts[i];
  return r;
}

// The orbit the headlines speak of: the first registered scene that declares a phase-error
// study (experiments/suite_use.h), the one scene every headline experiment runs.
std::string orbit_scene() {
  for (const auto& p : problem_registry())
    for (const auto& use : suite_uses(p.name))
      if (use.phase_error) return p.name;
  return "";
}

// The headline pair, from the declared properties: the course's lowest-order explicit method
// that is not symplectic and its lowest-order symplectic one (showcase_solvers(1)).
std::pair<std::string, std::string> energy_pair() {
  std::string plain, symplectic;
  for (const auto& s : showcase_solvers(1)) {
    const bool is = find_solver(s).properties.symplectic;
    if (is && symplectic.empty()) symplectic = s;
    if (!is && plain.empty()) plain = s;
  }
  return {plain, symplectic};
}

// The solvers whose regions the headline reads: the headline methods and the first hand-written
// implicit one (the contrast: stable on the whole axis).
std::vector<std::string> region_solvers() {
  std::vector<std::string> out = showcase_solvers(1);
  for (const auto& e : solver_registry())
    if (e.family == "hand-written" && e.properties.implicit) {
      out.push_back(e.name);
      break;
    }
  return out;
}

}  // namespace

std::optional<double> log_log_slope(const std::vector<std::pair<double, double>>& points) {
  LineFit fit;
  for (const auto& [x, y] : points)
    if (x > 0 && y > 0) fit.add(std::log(x), std::log(y));
  if (fit.count() < 2) return std::nullopt;
  return fit.slope();
}

std::optional<Headline> energy_headline(const Tables& tables) {
  const std::string scene = orbit_scene();
  const auto [plain, symplectic] = energy_pair();
  const CsvTable* t = table(tables, "energy-" + scene);
  if (!t) return std::nullopt;
  struct Run {
    std::string cls;
    double worst = 0, dt = 0, t_end = 0;
  };
  std::map<std::string, Run> runs;
  for (const auto& r : t->records()) {
    Run& run = runs[r.text("solver")];
    if (const auto e = number(r, "energy_error")) run.worst = std::max(run.worst, std::abs(*e));
    if (r.text("last") == "1") {
      run.cls = r.text("energy_class");
      run.dt = number(r, "dt").value_or(0);
      run.t_end = number(r, "t_end").value_or(0);
    }
  }
  const auto euler = runs.find(plain), verlet = runs.find(symplectic);
  if (euler == runs.end() || verlet == runs.end() || euler->second.cls.empty() || verlet->second.cls.empty())
    return std::nullopt;
  Headline h{"energy", {"energy-" + scene + "-other", "energy-" + scene + "-symplectic"}, "Energy on the orbit", ""};
  h.sentence = "On " + scene + " at dt = " + sig(euler->second.dt) + " over T = " + sig(euler->second.t_end) +
               ", " + plain + "'s energy error is " + euler->second.cls + " and reaches " + sig(euler->second.worst) +
               " E_scale, " + symplectic + "'s is " + verlet->second.cls + " and stays at most " +
               sig(verlet->second.worst) + " E_scale.";
  return h;
}

std::optional<Headline> convergence_headline(const Tables& tables) {
  const std::string scene = orbit_scene();
  const CsvTable* t = table(tables, "convergence-" + scene);
  if (!t) return std::nullopt;
  std::vector<std::string> solvers;
  std::map<std::string, std::pair<double, double>> order;  // fitted, declared
  for (const auto& r : t->records()) {
    if (r.text("family") != "hand-written") continue;
    const std::string s = r.text("solver");
    const auto fitted = number(r, "fitted_order"), declared = number(r, "declared_order");
    if (!fitted || !declared || order.count(s)) continue;
    solvers.push_back(s);
    order[s] = {*fitted, *declared};
  }
  if (solvers.empty()) return std::nullopt;
  std::vector<std::string> parts;
  int agree = 0;
  for (const auto& s : solvers) {
    const auto [fitted, declared] = order[s];
    const bool differs = std::abs(fitted - declared) > 0.15;
    agree += !differs;
    parts.push_back(s + " " + format_order(fitted) + (differs ? " (declared " + format_order(declared) + ")" : ""));
  }
  Headline h{"convergence", {"convergence-" + scene + "-hand-written"}, "Orders of convergence", ""};
  h.sentence = "On " + scene + ", " + std::to_string(agree) + " of " + std::to_string(solvers.size()) +
               " hand-written solvers show their declared order within 0.15; fitted orders: " + list(parts) + ".";
  return h;
}

std::optional<Headline> phase_headline(const Tables& tables) {
  const std::string scene = orbit_scene();
  const CsvTable* t = table(tables, "phase-error-" + scene);
  if (!t) return std::nullopt;
  double last_orbit = 0;
  for (const auto& r : t->records()) last_orbit = std::max(last_orbit, number(r, "orbit").value_or(0));
  std::vector<std::string> solvers;
  std::map<std::string, std::vector<std::pair<double, double>>> points;
  for (const auto& r : t->records()) {
    const auto orbit = number(r, "orbit"), time = number(r, "t"), e = number(r, "phase_error");
    if (!orbit || !time || !e || *orbit < last_orbit / 10) continue;
    const std::string s = r.text("solver");
    if (!points.count(s)) solvers.push_back(s);
    points[s].push_back({*time, std::abs(*e)});
  }
  std::vector<std::string> parts;
  for (const auto& s : solvers)
    if (const auto slope = log_log_slope(points[s])) parts.push_back(s + " $t^{" + format_fixed(*slope, 1) + "}$");
  if (parts.empty()) return std::nullopt;
  Headline h{"trajectories", {"phase-error-" + scene}, "Phase error grows", ""};
  h.sentence = "From orbit " + sig(last_orbit / 10) + " to " + sig(last_orbit) + " of " + scene + " the phase error grows as " +
               join_words(parts) + " (least-squares slope of log |Δλ| against log t).";
  return h;
}

std::optional<Headline> stability_headline(const Tables& tables) {
  std::vector<std::string> parts;
  double step = 0;
  for (const std::string& s : region_solvers()) {
    const CsvTable* t = table(tables, "stability-regions-" + s);
    if (!t) continue;
    // The real axis of the grid: the row closest to Im z = 0, walked left from Re z = 0
    // while one step is stable.
    std::vector<std::pair<double, bool>> axis;
    double closest = INFINITY;
    for (const auto& r : t->records()) closest = std::min(closest, std::abs(number(r, "im").value_or(INFINITY)));
    for (const auto& r : t->records())
      if (std::abs(number(r, "im").value_or(INFINITY)) == closest)
        axis.push_back({number(r, "re").value_or(NAN), r.text("stable") == "1"});
    std::sort(axis.begin(), axis.end());
    if (axis.size() > 1) step = axis[1].first - axis[0].first;
    double reach = 0;
    bool whole = true;
    for (auto p = axis.rbegin(); p != axis.rend(); ++p) {
      if (p->first > 0) continue;
      if (!p->second) {
        whole = false;
        break;
      }
      reach = p->first;
    }
    if (axis.empty()) continue;
    parts.push_back(s + (whole ? " on the whole axis shown (to Re z = " + sig(reach) + ")" : " down to Re z = " + sig(reach)));
  }
  if (parts.empty()) return std::nullopt;
  Headline h{"stability-regions", {"stability-regions-1"}, "Stability regions", ""};
  h.sentence = "One step on y' = z y is stable on the negative real axis: " + list(parts) +
               " (grid step " + sig(step) + ").";
  return h;
}

std::optional<Headline> work_precision_headline(const Tables& tables) {
  const std::string scene = orbit_scene();
  const CsvTable* t = table(tables, "work-precision-" + scene);
  if (!t) return std::nullopt;
  std::vector<std::string> solvers;
  std::vector<std::pair<std::string, std::pair<double, double>>> runs;  // solver, (error, f-evaluations)
  for (const auto& r : t->records()) {
    if (r.text("family") != "hand-written" || r.text("kind") != "fixed") continue;
    const std::string s = r.text("solver");
    if (std::find(solvers.begin(), solvers.end(), s) == solvers.end()) solvers.push_back(s);
    const auto e = number(r, "error"), f = number(r, "f_evals");
    if (e && f) runs.push_back({s, {*e, *f}});
  }
  // The finest power of ten two solvers reach (a quick run's sweep stops short of 1e-6).
  const auto cheapest_to = [&](double target) {
    std::map<std::string, double> c;
    for (const auto& [s, ef] : runs)
      if (ef.first <= target && (!c.count(s) || ef.second < c[s])) c[s] = ef.second;
    return c;
  };
  double target = 0;
  std::map<std::string, double> cheapest;
  for (int k = 2; k <= 8; ++k)
    if (const auto c = cheapest_to(std::pow(10.0, -k)); c.size() >= std::min<size_t>(2, solvers.size()))
      target = std::pow(10.0, -k), cheapest = c;
  if (cheapest.empty()) return std::nullopt;
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [s, f] : cheapest) ranked.push_back({f, s});
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> parts;
  for (size_t i = 0; i < ranked.size() && i < 3; ++i) parts.push_back(ranked[i].second + " " + sig(ranked[i].first));
  const size_t missing = solvers.size() - cheapest.size();
  Headline h{"work-precision", {"work-precision-" + scene + "-hand-written"}, "Work against precision", ""};
  h.sentence = "To reach error " + sig(target) + " at T on " + scene + " (the finest the sweep reaches with two solvers) "
               "the cheapest hand-written runs take " + join_words(parts) + " f-evaluations; " + std::to_string(missing) +
               " of " + std::to_string(solvers.size()) + " hand-written solvers do not reach it.";
  return h;
}

std::optional<Headline> stiffness_headline(const Tables& tables) {
  const CsvTable* t = table(tables, "stiffness-rope-chain");
  if (!t) return std::nullopt;
  struct Best {
    double f = INFINITY;
    std::string solver;
  };
  std::vector<double> values;
  std::map<double, std::pair<Best, Best>> best;  // explicit, implicit
  for (const auto& r : t->records()) {
    const auto v = number(r, "value"), f = number(r, "rhs_evals");
    if (!v || !f || r.text("met") != "1" || r.text("minimal") != "1") continue;
    if (!best.count(*v)) values.push_back(*v);
    Best& b = r.text("implicit") == "1" ? best[*v].second : best[*v].first;
    if (*f < b.f) b = {*f, r.text("solver")};
  }
  std::sort(values.begin(), values.end());
  std::vector<std::string> parts;
  std::optional<double> crossover;
  for (double v : values) {
    const auto& [e, i] = best[v];
    if (e.solver.empty() || i.solver.empty()) continue;
    parts.push_back("at stiffness " + sig(v) + " explicit " + e.solver + " " + sig(e.f) + ", implicit " +
                    i.solver + " " + sig(i.f));
    if (!crossover && i.f < e.f) crossover = v;
  }
  if (parts.empty()) return std::nullopt;
  Headline h{"stiffness", {"stiffness-rope-chain"}, "Stiffness crossover", ""};
  h.sentence = "Fewest f-evaluations to the target error on the rope chain: " + list(parts) + "; " +
               (crossover ? "implicit is cheaper from stiffness " + sig(*crossover) + " on."
                          : "implicit is never cheaper in this range.");
  return h;
}

std::optional<Headline> errata_headline(const Tables& tables) {
  const CsvTable* t = table(tables, "claims");
  if (!t) return std::nullopt;
  std::map<std::string, int> verdicts;
  std::vector<std::string> errata;
  for (const auto& r : t->records()) {
    ++verdicts[r.text("observed")];
    if (!r.text("erratum").empty()) errata.push_back(r.text("id"));
  }
  std::vector<std::string> counts;
  for (const auto& [v, n] : verdicts) counts.push_back(std::to_string(n) + " " + v);
  Headline h{"claims", {}, "The notes' claims and errata", ""};
  if (!errata.empty()) h.figures.push_back("claim-" + errata.front());
  h.sentence = "Of the " + std::to_string(t->rows.size()) + " claims of the course's notes checked, " +
               list(counts) + "; " + std::to_string(errata.size()) + " carry an erratum" +
               (errata.empty() ? "" : " (" + list(errata) + ")") + ".";
  return h;
}

std::vector<Headline> key_findings(const Tables& tables) {
  std::vector<Headline> r;
  for (const auto& make : {energy_headline, convergence_headline, phase_headline, stability_headline,
                           work_precision_headline, stiffness_headline, errata_headline})
    if (auto h = make(tables)) r.push_back(std::move(*h));
  return r;
}

std::vector<std::pair<std::string, std::string>> glossary() {
  return {
      {"E_scale", "the scale energy errors are divided by: |E0|, the starting energy's size, unless E0 can be 0 "
                  "(then the scene states its own scale); an error of 0.01 E_scale is 1 % of it"},
      {"GAIN / LOSS / BOUNDED",
       "an energy run's class over the horizon: BOUNDED when the fitted drift moves the error by no more than "
       "its oscillation and every error is below 0.1 (or all at round-off); otherwise GAIN or LOSS by the "
       "drift's sign. FAILED: the run stopped (blow-up or solver failure)"},
      {"ω_max·dt", "the step times the scene's largest angular frequency; an explicit method is stable only while "
                   "it stays inside its stability interval (2 for Euler and Verlet on an oscillator)"},
      {"f-evaluations", "calls of the right-hand side f(t, y): the reproducible measure of work (wall time depends "
                        "on the machine); Jacobian evaluations are counted apart"},
      {"met", "a run met its target: its error at the horizon is at most the target error"},
      {"scd", "significant correct digits (the IVP Test Set's measure): -log10 of the largest relative component "
              "error at T; scd 6 is six correct digits"},
      {"truth error bar", "the error of the reference solution itself where there is no exact one; errors below it "
                          "are not resolved and are marked"},
      {"order (fitted, declared)", "the slope of log error against log dt over the asymptotic window, and the "
                                   "order the solver's source states"},
      {"CONFIRMED / REFUTED / DEPENDS", "a claim of the notes measured: holds, does not hold, or holds for some "
                                        "of its cases only; an erratum is the corrected sentence"},
  };
}

}  // namespace solverlab
