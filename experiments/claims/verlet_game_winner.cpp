// verlet-game-winner — "Verlet Integration: A Game Winner!": "more stable, much faster".
// Scope: against the forward methods the slides have taught by then (Higher-Order
// Implicit Methods: "We already learned these 'forward' methods: Euler, Midpoint,
// Runge-Kutta RK-N"), rk4 standing for RK-N (New: Runge-Kutta RK-3, RK-4: "'Standard'").
// Measure, two parts (each half of the sentence):
//  much faster: the f-evaluations velocity-verlet, euler, midpoint and rk4 need to reach each
//    error target of kTargets (error of the state at T, max norm, against the exact
//    solution) on harmonic (omega = 1) and kepler (e = 0.6), T = kHorizon (8 periods of
//    either, a long run as in a game; not a whole number of periods, where a symplectic
//    method's periodic error cancels; see Why for short runs), from the
//    `cheapest` search (experiments/metrics/cheapest.h) with a budget of kMaxSteps steps.
//    Per (scene, target): the ratio r = (the cheaper rival's f-evals) / (verlet's); a rival
//    that never reached the target counts the budget's f-evals, a lower bound. CONFIRMED
//    when r >= kMuchFaster, REFUTED when r < kMuchFaster (a lower bound below it: NOT
//    DECIDED), NOT DECIDED when verlet missed the target. 2 scenes x 3 targets = 6 cases.
//  more stable: the largest stable dt (stability(), the `stability` command) per
//    f-evaluation of a step (what a step costs: a method with 4 evaluations per step must
//    take steps 4 times larger to be as cheap) on harmonic and spring-pendulum: CONFIRMED
//    when verlet's exceeds every rival's (a rival with no stability interval counts 0),
//    else REFUTED. 2 cases.
// Verdict: the 8 cases combined (DEPENDS: the detail names the half that holds).
// Beyond the slide: "much faster" against euler and midpoint alone (the rivals this claim
// first had), and the largest stable dt per step rather than per f-evaluation.
// rk4 (s = 4, p = 4): on the oscillator its error per step is y^5/120 (phase), so at a
// target e over T it needs T (T/(120 e))^(1/4) steps, 4 f-evals each, against Verlet's
// T sqrt(T/(24 e)): at e = 1e-2, T = 50 rk4 needs ~510 f-evals, Verlet ~720: rk4 is
// cheaper at every target here, and the gap widens as e shrinks. Its stability interval
// is 2 sqrt 2 per step, 0.71 per f-evaluation, against Verlet's 2.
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
#include "support/names.h"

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
  const double f_evals = c.met ? double(c.rhs_evals) : double(kMaxSteps) * make_solver(solver)->f_evals_per_step().value();
  return {f_evals, double(c.rhs_evals), c.met, c.error};
}

// The largest stable dt; 0 when there is none (no stability interval, none found).
double stable_limit(const std::string& scene, const std::string& solver) {
  const Stability st = stability({scene, {}, solver});
  return st.no_interval || !st.max_stable_dt ? 0 : *st.max_stable_dt;
}

double f_evals_per_step(const std::string& solver) { return double(make_solver(solver)->f_evals_per_step().value()); }

// "much faster" over some rivals, per (scene, target): the cases and the ratios decided.
struct WorkCase {
  std::string label;
  double verlet = 0;  // verlet's f-evals
  bool verlet_met = false;
  std::map<std::string, Cost> rivals;
};
ClaimCase faster_case(const WorkCase& w, const std::vector<std::string>& rivals, const std::string& verlet) {
  double cheaper = INFINITY;
  bool bound = false;  // the cheaper rival's cost is only a lower bound
  std::string cheaper_name;
  for (const auto& r : rivals) {
    const Cost& k = w.rivals.at(r);
    if (k.f_evals < cheaper) cheaper = k.f_evals, bound = !k.met, cheaper_name = r;
  }
  const double ratio = cheaper / w.verlet;
  const Verdict verdict = !w.verlet_met           ? Verdict::not_decided
                          : ratio >= kMuchFaster ? Verdict::confirmed
                          : bound                ? Verdict::not_decided
                                                 : Verdict::refuted;
  return {w.label, "f-evals of the cheapest rival (" + cheaper_name + (bound ? ", a lower bound" : "") + ") / " +
                       verlet + "'s",
          ratio, verdict};
}

}  // namespace

Claim verlet_game_winner_claim() {
  Claim c;
  c.id = "verlet-game-winner";
  c.slide = "Verlet Integration: A Game Winner!";
  c.quote = "MORE ingenious, more stable, much faster, much more compact, no iteration,";
  c.scope = "velocity Verlet against the forward methods the slides have taught by then: Euler, Midpoint and "
            "Runge-Kutta RK-N (rk4, the 'Standard' one); 'much faster' as the f-evaluations to reach an error "
            "target on a long run, 'more stable' as the largest stable step per f-evaluation (the work a step "
            "costs), on oscillating scenes";
  c.statement = "much faster: on harmonic (omega=1) and kepler (e=0.6), T = " + num(kHorizon) + ", to reach a final error of " +
                num_list(kTargets) + " (cheapest run, at most " + std::to_string(kMaxSteps) + " steps) velocity-verlet "
                "needs at least " + num(kMuchFaster) + " times fewer f-evaluations than the cheapest of euler, "
                "midpoint and rk4 (6 cases); more stable: its largest stable dt per f-evaluation (stability "
                "measurement) on harmonic and spring-pendulum exceeds each of theirs (2 cases).";
  c.experiment = "cheapest-run searches per target, and stability limits, of velocity-verlet, midpoint and euler";
  c.expected = Verdict::depends;
  c.condition = "more stable per f-evaluation than euler, midpoint and rk4 (Verlet 2 per evaluation, rk4 2 sqrt 2 "
                "per 4 evaluations); much faster than euler and midpoint, but not than rk4, which reaches every "
                "target here with fewer f-evaluations (its error falls like h^4)";
  c.reasoning = "At a target e a method of order p with s f-evals per step and error C h^p costs s T (C/e)^(1/p). "
                "Verlet (s=1, p=2) beats euler (s=1, p=1) by a factor growing like e^(-1/2); midpoint (s=2, p=2) "
                "by 2 sqrt(C_mid/C_verlet): 4 on the oscillator (phase error per step y^3/6 against y^3/24, "
                "y = omega h), about 2 expected on kepler (no closed form: the 2 f-evals per step), above " +
                num(kMuchFaster) + " either way, for the secular phase errors that dominate a long run (a short "
                "run also feels Verlet's bounded periodic error, which depends on where T falls on the orbit). Verlet is stable to omega h = 2; euler (|R|^2 = 1 + y^2) and "
                "midpoint (1 + y^4/4) have no stability interval on an undamped oscillator. rk4 (s=4, p=4), phase error "
                "y^5/120 per step: T (T/(120 e))^(1/4) steps, x4 f-evals, against Verlet's T sqrt(T/(24 e)): about "
                "510 against 720 at e = 1e-2, T = 50, and fewer still at smaller e; its interval 2 sqrt 2 is 0.71 "
                "per f-evaluation.";
  c.plot = {"f-evaluations", "error of the state at T (max norm)", true, true,
            "Per scene and solver, one point per error target: the cheapest run the search found that reached "
            "it, its f-evaluations and its error at T (for a target a solver did not reach within " +
                std::to_string(kMaxSteps) + " steps: its run with the smallest error), log-log."};
  c.solvers = {"velocity-verlet", "midpoint", "euler", "rk4"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const std::string verlet = ctx.solver("velocity-verlet");
    const std::vector<std::string> rivals = {ctx.solver("euler"), ctx.solver("midpoint"), ctx.solver("rk4")};
    const std::vector<std::string> first_rivals(rivals.begin(), rivals.begin() + 2);  // beyond: euler, midpoint
    std::vector<WorkCase> work;
    for (const auto& scene : kWorkScenes) {
      std::map<std::string, std::vector<double>> xs, ys;
      for (double target : kTargets) {
        WorkCase w;
        w.label = scene + " error " + num(target);
        const Cost v = cost(scene, verlet, target);
        w.verlet = v.f_evals, w.verlet_met = v.met;
        xs[verlet].push_back(v.run_f_evals), ys[verlet].push_back(v.error.value_or(NAN));
        for (const auto& r : rivals) {
          if (w.rivals.count(r)) continue;  // a substitution made two rivals one
          const Cost k = cost(scene, r, target);
          w.rivals[r] = k;
          xs[r].push_back(k.run_f_evals), ys[r].push_back(k.error.value_or(NAN));
          o.evidence.push_back({w.label + " f-evals " + r + "/" + verlet + (k.met ? "" : " (not reached: a lower bound)"),
                                k.f_evals / v.f_evals});
        }
        work.push_back(w);
        o.cases.push_back(faster_case(w, rivals, verlet));
      }
      for (const auto& [s, x] : xs) add_series(o, scene + " " + s, x, ys[s]);
    }
    const std::vector<ClaimCase> faster(o.cases.begin(), o.cases.end());
    std::vector<ClaimCase> per_step;  // beyond: the largest stable dt per step, not per f-evaluation
    for (const auto& scene : kStabilityScenes) {
      const double v = stable_limit(scene, verlet) / f_evals_per_step(verlet);
      double best = 0, best_per_step = 0;
      std::string best_name;
      for (const auto& r : rivals) {
        const double limit = stable_limit(scene, r), k = limit / f_evals_per_step(r);
        if (k > best) best = k, best_name = r;
        best_per_step = std::max(best_per_step, limit);
        o.evidence.push_back({scene + " " + r + " largest stable dt", limit});
      }
      o.evidence.push_back({scene + " " + verlet + " largest stable dt", v * f_evals_per_step(verlet)});
      o.cases.push_back({scene + " stability", "largest stable dt per f-evaluation of " + verlet + " over the best rival's" +
                                                   (best_name.empty() ? "" : " (" + best_name + ")"),
                         best > 0 ? v / best : INFINITY, holds_if(v > best)});
      const double raw = v * f_evals_per_step(verlet);
      per_step.push_back({scene + " stability per step", "largest stable dt of " + verlet + " over the rivals' largest",
                          best_per_step > 0 ? raw / best_per_step : INFINITY, holds_if(raw > best_per_step)});
    }
    const std::vector<ClaimCase> stable(o.cases.begin() + long(faster.size()), o.cases.end());
    o.verdict = combine_cases(o.cases);
    const auto half = [](const std::vector<ClaimCase>& cases) {
      const Verdict v = combine_cases(cases);
      return v == Verdict::confirmed ? std::string("holds in every case")
             : v == Verdict::refuted ? "fails in every case (" + cases_with(cases, Verdict::refuted) + ")"
                                     : split_detail(cases, v);
    };
    std::vector<double> ratios;
    for (const auto& k : faster) ratios.push_back(k.value);
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    o.detail = "more stable (largest stable step per f-evaluation) " + half(stable) + "; much faster (>= " +
               num(kMuchFaster) + "x fewer f-evaluations than the cheapest of " + join_words(rivals) + ") " +
               half(faster) + ", the cheapest rival needing " + format_significant(*lo, 3) + " to " +
               format_significant(*hi, 3) + " times " + verlet + "'s f-evaluations";
    std::vector<ClaimCase> against_first;
    for (const auto& w : work) against_first.push_back(faster_case(w, first_rivals, verlet));
    const Verdict f = combine_cases(against_first);
    o.beyond.push_back({"much faster than " + join_words(first_rivals) + " alone (without RK-N)", f, split_detail(against_first, f)});
    const Verdict p = combine_cases(per_step);
    o.beyond.push_back({"a larger stable step per step, not per f-evaluation", p, split_detail(per_step, p)});
    return o;
  };
  return c;
}

}  // namespace solverlab
