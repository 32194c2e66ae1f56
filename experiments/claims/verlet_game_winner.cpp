// verlet-game-winner — "Verlet Integration: A Game Winner!": "more stable, much faster".
// Measure, two parts:
//  much faster: the f-evaluations velocity-verlet, midpoint and euler need to reach each
//    error target of kTargets (error of the state at T, max norm, against the exact
//    solution) on harmonic (omega = 1) and kepler (e = 0.6), T = kHorizon (8 periods of
//    either, a long run as in a game; not a whole number of periods, where a symplectic
//    method's periodic error cancels; see Why for short runs), from the
//    `cheapest` search (experiments/metrics/cheapest.h) with a budget of kMaxSteps steps.
//    Per (scene, target): the ratio r = (the cheaper rival's f-evals) / (verlet's); a rival
//    that never reached the target counts the budget's f-evals, a lower bound. CONFIRMED
//    when r >= kMuchFaster, REFUTED when r < kMuchFaster (a lower bound below it: NOT
//    DECIDED), NOT DECIDED when verlet missed the target. 2 scenes x 3 targets = 6 cases.
//  more stable: the largest stable dt (stability(), the `stability` command) on harmonic
//    and spring-pendulum: CONFIRMED when verlet's exceeds both rivals' (a rival with no
//    stability interval counts 0), else REFUTED. 2 cases.
// Claim: the 8 cases combined.
// Why: error ~ C h^p at cost ~ s T/h f-evals (s evaluations per step, order p), so at a
// target e the cost is s T (C/e)^(1/p). Verlet (s = 1, p = 2) against euler (1, 1): the
// ratio grows like e^(-1/2), without bound. Against midpoint (s = 2, p = 2): 2 sqrt(C_mid /
// C_verlet); on the oscillator the phase errors per step are y^3/6 and y^3/24 (y = omega h),
// C_mid/C_verlet = 4: r = 4. On kepler no such constant is known in closed form: the
// factor 2 of f-evals per step is the expectation (kMuchFaster = 1.5 leaves C_mid as low
// as 0.56 C_verlet). These are the secular (phase) errors, growing like T; a short run is
// also decided by the bounded periodic O(h^2) error of Verlet's modified orbit (Hairer,
// Lubich & Wanner, IX.3, X.3), which on an eccentric orbit depends on where T falls, so
// the statement tests a long run. Stability: Verlet's limit is omega h = 2; euler (|R|^2 = 1 + y^2) and
// midpoint (1 + y^4/4) have no stability interval on an undamped oscillator.
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/cheapest.h"
#include "experiments/metrics/stability.h"
#include "support/format.h"

namespace solverlab {
namespace {

const std::vector<std::string> kWorkScenes = {"harmonic", "kepler"};
const std::vector<std::string> kStabilityScenes = {"harmonic", "spring-pendulum"};
const std::vector<double> kTargets = {1e-2, 1e-3, 1e-4};
constexpr long kMaxSteps = 1L << 19;
constexpr double kMuchFaster = 1.5;
constexpr double kHorizon = 50;  // ~8 periods, not a whole number: no periodic error cancels at T

struct Cost {
  double f_evals = 0;      // to reach the target; a lower bound when !met
  double run_f_evals = 0;  // of the run returned (the closest one when !met)
  bool met = false;
  std::optional<double> error;
};

Cost cost(const std::string& scene, const std::string& solver, double target) {
  CheapestRequest rq;
  rq.problem = scene;
  rq.solver = solver;
  rq.t_end = kHorizon;
  rq.target = target;
  rq.max_steps = kMaxSteps;
  rq.repeat = 1;
  const Cheapest c = cheapest(rq);
  // Not reached: the search's last run was at the budget, so more than its f-evals.
  const double f_evals = c.met ? double(c.rhs_evals) : double(kMaxSteps) * make_solver(solver)->f_evals_per_step();
  return {f_evals, double(c.rhs_evals), c.met, c.error};
}

// The largest stable dt; 0 when there is none (no stability interval, none found).
double stable_limit(const std::string& scene, const std::string& solver) {
  const Stability st = stability({scene, {}, solver});
  return st.no_interval || !st.max_stable_dt ? 0 : *st.max_stable_dt;
}

}  // namespace

Claim verlet_game_winner_claim() {
  Claim c;
  c.id = "verlet-game-winner";
  c.slide = "Verlet Integration: A Game Winner!";
  c.quote = "MORE ingenious, more stable, much faster, much more compact, no iteration,";
  c.statement = "much faster: on harmonic (omega=1) and kepler (e=0.6), T = " + num(kHorizon) + ", to reach a final error of " +
                num_list(kTargets) + " (cheapest run, at most " + std::to_string(kMaxSteps) + " steps) velocity-verlet "
                "needs at least " + num(kMuchFaster) + " times fewer f-evaluations than the cheaper of midpoint and "
                "euler (6 cases); more stable: its largest stable dt (stability measurement) on harmonic and "
                "spring-pendulum exceeds both midpoint's and euler's (2 cases).";
  c.experiment = "cheapest-run searches per target, and stability limits, of velocity-verlet, midpoint and euler";
  c.expected = Verdict::confirmed;
  c.reasoning = "At a target e a method of order p with s f-evals per step and error C h^p costs s T (C/e)^(1/p). "
                "Verlet (s=1, p=2) beats euler (s=1, p=1) by a factor growing like e^(-1/2); midpoint (s=2, p=2) "
                "by 2 sqrt(C_mid/C_verlet): 4 on the oscillator (phase error per step y^3/6 against y^3/24, "
                "y = omega h), about 2 expected on kepler (no closed form: the 2 f-evals per step), above " +
                num(kMuchFaster) + " either way, for the secular phase errors that dominate a long run (a short "
                "run also feels Verlet's bounded periodic error, which depends on where T falls on the orbit). Verlet is stable to omega h = 2; euler (|R|^2 = 1 + y^2) and "
                "midpoint (1 + y^4/4) have no stability interval on an undamped oscillator.";
  c.plot = {"f-evaluations", "error of the state at T (max norm)", true, true,
            "Per scene and solver, one point per error target: the cheapest run the search found that reached "
            "it, its f-evaluations and its error at T (for a target a solver did not reach within " +
                std::to_string(kMaxSteps) + " steps: its run with the smallest error), log-log."};
  c.solvers = {"velocity-verlet", "midpoint", "euler"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const std::string verlet = ctx.solver("velocity-verlet");
    const std::vector<std::string> rivals = {ctx.solver("midpoint"), ctx.solver("euler")};
    std::vector<double> ratios;
    for (const auto& scene : kWorkScenes) {
      std::map<std::string, std::vector<double>> xs, ys;
      for (double target : kTargets) {
        const Cost v = cost(scene, verlet, target);
        xs[verlet].push_back(v.run_f_evals), ys[verlet].push_back(v.error.value_or(NAN));
        double cheaper = INFINITY;
        bool bound = false;  // the cheaper rival's cost is only a lower bound
        std::string cheaper_name;
        for (const auto& r : rivals) {
          const Cost k = cost(scene, r, target);
          xs[r].push_back(k.run_f_evals), ys[r].push_back(k.error.value_or(NAN));
          o.evidence.push_back({scene + " error " + num(target) + " f-evals " + r + "/" + verlet +
                                    (k.met ? "" : " (not reached: a lower bound)"),
                                k.f_evals / v.f_evals});
          if (k.f_evals < cheaper) cheaper = k.f_evals, bound = !k.met, cheaper_name = r;
        }
        const double ratio = cheaper / v.f_evals;
        const Verdict verdict = !v.met                  ? Verdict::not_decided
                                : ratio >= kMuchFaster ? Verdict::confirmed
                                : bound                ? Verdict::not_decided
                                                       : Verdict::refuted;
        if (v.met && !bound) ratios.push_back(ratio);
        o.cases.push_back({scene + " error " + num(target), "f-evals of the cheaper rival (" + cheaper_name +
                               (bound ? ", a lower bound" : "") + ") / " + verlet + "'s",
                           ratio, verdict});
      }
      for (const auto& s : std::vector<std::string>{verlet, rivals[0], rivals[1]})
        add_series(o, scene + " " + s, xs[s], ys[s]);
    }
    const std::vector<ClaimCase> faster(o.cases.begin(), o.cases.end());
    std::string limits;
    for (const auto& scene : kStabilityScenes) {
      const double v = stable_limit(scene, verlet);
      double best_rival = 0;
      std::string text = scene + ": " + verlet + " " + format_significant(v, 3);
      for (const auto& r : rivals) {
        const double k = stable_limit(scene, r);
        best_rival = std::max(best_rival, k);
        text += ", " + r + " " + (k > 0 ? format_significant(k, 3) : std::string("none"));
        o.evidence.push_back({scene + " " + r + " largest stable dt", k});
      }
      o.evidence.push_back({scene + " " + verlet + " largest stable dt", v});
      o.cases.push_back({scene + " stability", "largest stable dt of " + verlet + " over the rivals' larger",
                         best_rival > 0 ? v / best_rival : INFINITY, holds_if(v > best_rival)});
      limits += (limits.empty() ? "" : "; ") + text;
    }
    o.verdict = combine_cases(o.cases);
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    o.detail = (ratios.empty() ? verlet + " reached no target a rival reached"
                               : "the cheaper rival needed " + format_significant(*lo, 3) + " to " +
                                     format_significant(*hi, 3) + " times " + verlet + "'s f-evaluations where it "
                                     "reached the target") +
               "; much faster (>= " + num(kMuchFaster) + "x) at " + cases_with(faster, Verdict::confirmed) +
               (cases_with(faster, Verdict::refuted) == "none" ? "" : ", not at " + cases_with(faster, Verdict::refuted)) +
               "; largest stable dt: " + limits;
    return o;
  };
  return c;
}

}  // namespace solverlab
