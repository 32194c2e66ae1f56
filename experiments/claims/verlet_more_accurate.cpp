// verlet-more-accurate — "Verlet Integration: A Game Winner!" opens "MORE rigorous, MORE
// accurate, and yet" (the next line, "more stable, much faster, ...", is verlet-game-winner).
// Scope: velocity Verlet against the forward methods the slides list before it (Euler,
// Midpoint, Runge-Kutta RK-N: here rk3 and rk4), at equal work -- the same number of
// f-evaluations over the run, so each rival's step is its f-evaluations per step times
// Verlet's -- on conservative scenes in their asymptotic range: the oscillator (T = 10),
// kepler e = 0.3 (one orbit) and the spring pendulum (T = 2).
// Measure per scene and rival: Verlet's global error at T over the rival's. Case: CONFIRMED
// (Verlet more accurate) when the ratio is below 1, REFUTED otherwise. Claim: combine_cases.
// Theory: Verlet is second order with one f-evaluation per step; at equal work a p-th order
// rival with s evaluations per step runs at s h, its error ~ C (s h)^p. Against Euler (p = 1)
// and midpoint (p = 2, s = 2: 4x Verlet's step squared) Verlet wins; RK3 (third order, step
// 3h) and RK4 (fourth, step 4h) win once h is small (Hairer, Lubich & Wanner, Geometric
// Numerical Integration, I.3; the oscillator's phase errors h^2/24 against (4h)^4/120).
#include <algorithm>
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "support/format.h"

namespace solverlab {
namespace {

struct Scene {
  std::string label, problem;
  std::vector<std::string> settings;
  double dt, t_end;  // Verlet's step and the horizon
};
const std::vector<Scene>& scenes() {
  static const std::vector<Scene> list = {{"harmonic", "harmonic", {}, 0.01, 10},
                                          {"kepler e=0.3", "kepler", {"eccentricity=0.3"}, 1e-3, 2 * M_PI},
                                          {"spring-pendulum", "spring-pendulum", {}, 1e-3, 2}};
  return list;
}
const char* const kRivals[] = {"euler", "midpoint", "rk3", "rk4"};

int evals_per_step(const std::string& spec) { return make_solver(spec)->f_evals_per_step().value_or(1); }

std::string scenes_text() {
  std::string text;
  for (const auto& s : scenes())
    text += (text.empty() ? "" : ", ") + s.label + " (Verlet dt=" + num(s.dt) + ", T=" +
            (s.t_end == 2 * M_PI ? std::string("2pi") : num(s.t_end)) + ")";
  return text;
}

}  // namespace

Claim verlet_more_accurate_claim() {
  Claim c;
  c.id = "verlet-more-accurate";
  c.slide = "Verlet Integration: A Game Winner!";
  c.quote = "MORE rigorous, MORE accurate, and yet";
  c.scope = "velocity Verlet against the forward methods the slides list before it (Euler, Midpoint, Runge-Kutta "
            "RK-N: rk3, rk4) at equal work (f-evaluations over the run), on conservative scenes in their asymptotic "
            "step range";
  c.statement = "global error at T of velocity-verlet over each rival's (euler, midpoint, rk3, rk4), the rival's step "
                "its f-evaluations per step times Verlet's, on " + scenes_text() + ": below 1 (more accurate) in every "
                "case. " + std::to_string(scenes().size() * std::size(kRivals)) + " cases.";
  c.experiment = "one run per solver and scene at equal f-evaluations";
  c.expected = Verdict::depends;
  c.condition = "more accurate than euler and midpoint at equal work; less accurate than rk3 and rk4";
  c.reasoning = "Verlet: order 2, one f-evaluation per step, error ~ C h^2. At equal work euler (order 1) runs at h: "
                "error ~ C' h, larger for small h; midpoint (order 2, 2 evaluations) runs at 2h: error ~ 4 C'' h^2, and "
                "on the oscillator Verlet's phase error h^2/24 per unit time is below midpoint's (2h)^2/6; rk3 at 3h and "
                "rk4 at 4h have errors ~ (3h)^3 and (4h)^4, smaller once h is small (rk4 on the oscillator: T (4h)^4/120 "
                "= 2e-7 at h = 0.01, T = 10, against Verlet's ~ T h^2/24 = 4e-5).";
  c.plot = {};
  c.solvers = {"velocity-verlet", "euler", "midpoint", "rk3", "rk4"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const std::string verlet = ctx.solver("velocity-verlet");
    const int verlet_evals = evals_per_step(verlet);
    for (const auto& s : scenes()) {
      const double verlet_error = global_error(s.problem, s.settings, verlet, s.dt, s.t_end);
      for (const char* name : kRivals) {
        const std::string rival = ctx.solver(name);
        const double dt = s.dt * evals_per_step(rival) / verlet_evals;
        const double ratio = verlet_error / global_error(s.problem, s.settings, rival, dt, s.t_end);
        o.cases.push_back({s.label + " against " + name + " (dt=" + num(dt) + ")", "error ratio verlet / rival", ratio,
                           std::isfinite(ratio) ? holds_if(ratio < 1) : Verdict::not_decided});
      }
    }
    o.verdict = combine_cases(o.cases);
    o.detail = "velocity-verlet more accurate at equal work against " + cases_with(o.cases, Verdict::confirmed) +
               "; less accurate against " + cases_with(o.cases, Verdict::refuted);
    return o;
  };
  return c;
}

}  // namespace solverlab
