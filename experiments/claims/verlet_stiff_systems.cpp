// verlet-stiff-systems — particles "enable stable solutions to stiff systems with Verlet
// Integration". Tested as: velocity-verlet keeps the rope chain (pinned, default gravity)
// stable at a fixed game frame step kFrameDt = 1/60 s as the chain gets stiffer, over
// masses n in kMasses x stiffness K in kStiffnesses = 6 cases (omega_max ~ 2 n sqrt(K/M)).
// Measure per case: one run of the stability measurement (stability_run: growth per step
// of the motion over its fixed number of steps; experiments/metrics/stability.h) at
// kFrameDt. Stable: CONFIRMED; unstable: REFUTED; a failed step: NOT DECIDED. Beside it,
// velocity-verlet's largest stable dt (stability(), the `stability` command) against
// the theory 2/omega_max, and implicit-euler at kFrameDt (the implicit contrast).
// Claim: the cases combined (DEPENDS: stable at the frame step on the soft chains only).
// Why: velocity Verlet is explicit; on a linear oscillator of frequency w its step matrix
// has unit-modulus eigenvalues only for w h <= 2 and a real eigenvalue < -1 beyond, so it
// is stable only for dt < 2/omega_max, which shrinks like 1/(n sqrt K): stiffness is
// exactly what it cannot step over. Backward Euler is A-stable (|R(z)| = 1/|1 - z| < 1
// for Re z <= 0, z != 0): stable at any dt on the chain's modes.
#include <algorithm>
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/stability.h"
#include "support/format.h"

namespace solverlab {
namespace {

const std::vector<int> kMasses = {2, 5, 20};
const std::vector<double> kStiffnesses = {100, 1e4};
constexpr double kFrameDt = 1.0 / 60;
constexpr double kVerletLimit = 2;  // omega_max dt at velocity Verlet's stability limit

StabilityRequest chain(int n, double k, const std::string& solver) {
  return {"rope-chain", {"masses=" + std::to_string(n), "stiffness=" + num(k)}, solver};
}

std::string settings_text(int n, double k) { return "n=" + std::to_string(n) + " K=" + num(k); }

// omega_max dt at the frame step (the scene's highest frequency: the formula in
// problems/rope_chain.cpp), per chain, and the chains where theory puts it below Verlet's limit.
double frame_product(int n, double k) {
  return make_problem("rope-chain", chain(n, k, "").settings)->highest_frequency() * kFrameDt;
}
std::string frame_products() {
  std::string text;  // appended piece by piece: operator+ chains here trip GCC 12's -Wstringop-overflow
  for (int n : kMasses)
    for (double k : kStiffnesses) {
      if (!text.empty()) text += ", ";
      text += settings_text(n, k);
      text += ": ";
      text += format_significant(frame_product(n, k), 2);
    }
  return text;
}
std::string theory_stable_chains() {
  std::string text;
  for (int n : kMasses)
    for (double k : kStiffnesses)
      if (frame_product(n, k) < kVerletLimit) {
        if (!text.empty()) text += ", ";
        text += settings_text(n, k);
      }
  return text.empty() ? std::string("none") : text;
}

std::string verdict_word(RunVerdict v) {
  return v == RunVerdict::stable ? "stable" : v == RunVerdict::unstable ? "unstable" : "failed";
}

}  // namespace

Claim verlet_stiff_systems_claim() {
  Claim c;
  c.id = "verlet-stiff-systems";
  c.slide = "4:Mass-Aggregate Particle Systems";
  c.quote = "Particles greatly SIMPLIFY Collision Detection, and enable stable solutions to stiff systems with "
            "Verlet Integration & others";
  std::vector<double> masses(kMasses.begin(), kMasses.end());
  c.scope = "velocity Verlet on stiff spring-mass systems (a rope chain stiffening with more masses and stiffer springs) at a game's fixed frame step, 1/60 s: 'stable solutions to stiff systems' read as stable at that step";
  c.statement = "rope-chain (pinned, gravity 9.81, L = M = 1), masses n = " + num_list(masses) + " x stiffness K = " +
                num_list(kStiffnesses) + " N/m: velocity-verlet is stable at the frame step dt = 1/60 s by the "
                "stability measurement (growth per step of a perturbation on the scene's linearisation, beyond the "
                "exact flow's, over " +
                std::to_string(StabilityRequest{}.steps) + " steps at most " + num(stability_growth_threshold) +
                "): 6 cases; beside it, velocity-verlet's largest stable dt against " + num(kVerletLimit) +
                "/omega_max and implicit-euler at 1/60 s.";
  c.experiment = "stability runs of the rope chain at the frame step, and velocity-verlet's stability limit";
  c.expected = Verdict::depends;
  c.condition = "velocity-verlet is stable at dt only where omega_max dt < " + num(kVerletLimit) +
                " (omega_max ~ 2 n sqrt(K/M)), by theory at 1/60 s on " + theory_stable_chains() +
                " only; implicit-euler is stable at 1/60 s on every chain";
  c.reasoning = "On x'' = -w^2 x velocity Verlet's step matrix [[1 - y^2/2, h], [-(w^2 h)(1 - y^2/4), 1 - y^2/2]] "
                "(y = w h) has trace 2 - y^2 and determinant 1: eigenvalues of modulus 1 for y <= 2, one below "
                "-1 beyond. The chain's fastest mode is omega_max = 2 n sqrt(K/M) sin((2n-1) pi/(2(2n+1))), "
                "omega_max/60 = " + frame_products() + ", so the frame step is stable on " + theory_stable_chains() +
                " only. Verlet gives stable solutions to a stiff "
                "system only with dt scaled down like 1/(n sqrt K); backward Euler (A-stable) needs no such "
                "scaling.";
  c.plot = {"highest frequency of the chain, ω_max (rad/s)", "step size dt (s)", true, true,
            "Per chain (n, K): velocity-Verlet's largest stable dt from the stability measurement, the theory "
            "limit " + num(kVerletLimit) + "/ω_max, and the frame step 1/60 s tested, against the chain's "
            "highest frequency, log-log."};
  c.solvers = {"velocity-verlet", "implicit-euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const std::string verlet = ctx.solver("velocity-verlet"), implicit = ctx.solver("implicit-euler");
    std::vector<double> omegas, limits, theory, frame;
    std::vector<double> limit_ratio;  // measured limit x omega_max
    int implicit_stable = 0, above_search = 0;
    for (int n : kMasses)
      for (double k : kStiffnesses) {
        const std::string settings = settings_text(n, k);
        const StepVerdict at_frame = stability_run(chain(n, k, verlet), kFrameDt);
        const Verdict v = at_frame.verdict == RunVerdict::stable     ? Verdict::confirmed
                          : at_frame.verdict == RunVerdict::unstable ? Verdict::refuted
                                                                     : Verdict::not_decided;
        o.cases.push_back({settings, verlet + " growth per step at dt=1/60 s", at_frame.growth, v});
        const Stability st = stability(chain(n, k, verlet));
        const StepVerdict contrast = stability_run(chain(n, k, implicit), kFrameDt);
        implicit_stable += contrast.verdict == RunVerdict::stable;
        o.evidence.push_back({settings + " " + implicit + " at 1/60 s " + verdict_word(contrast.verdict),
                              contrast.growth});
        if (!st.omega_max) continue;
        omegas.push_back(*st.omega_max);
        theory.push_back(kVerletLimit / *st.omega_max);
        frame.push_back(kFrameDt);
        limits.push_back(st.max_stable_dt ? *st.max_stable_dt : NAN);
        if (st.limit_above_search)
          ++above_search;  // stable at the search's largest dt: the limit is not measured
        else if (st.omega_max_dt)
          limit_ratio.push_back(*st.omega_max_dt);
        o.evidence.push_back({settings + " " + verlet + " omega_max x largest stable dt",
                              st.omega_max_dt ? *st.omega_max_dt : NAN});
      }
    add_series(o, verlet + " largest stable dt", omegas, limits);
    add_series(o, num(kVerletLimit) + "/ω_max (theory)", omegas, theory);
    add_series(o, "frame step 1/60 s", omegas, frame);
    o.verdict = combine_cases(o.cases);
    const auto [lo, hi] = std::minmax_element(limit_ratio.begin(), limit_ratio.end());
    o.detail = verlet + " was stable at 1/60 s for " + cases_with(o.cases, Verdict::confirmed) + " and unstable for " +
               cases_with(o.cases, Verdict::refuted) +
               (limit_ratio.empty() ? std::string("; no stability limit was measured")
                                    : "; its measured limit times omega_max was " + format_significant(*lo, 3) +
                                          " to " + format_significant(*hi, 3) + " (theory " + num(kVerletLimit) + ")") +
               (above_search ? "; stable at the largest dt searched on " + std::to_string(above_search) + " chains" : "") +
               "; " + implicit + " was stable at 1/60 s on " + std::to_string(implicit_stable) + " of " +
               std::to_string(o.cases.size()) + " chains";
    return o;
  };
  return c;
}

}  // namespace solverlab
