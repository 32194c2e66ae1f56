// backwind-more-stable — the backwind (implicit) methods: "MUCH Better stability!",
// "Enables larger timesteps", "Far more stable!".
// Measure: the largest stable step of the project's stability measurement
// (experiments/metrics/stability.h, the `stability` command: boundedness over kSteps steps),
// in omega_max dt units, for the course's iterative backwind methods backwind-euler and
// backwind-midpoint with k = kIterations corrections per step, and for the references
// euler, midpoint (explicit) and velocity-verlet.
// Range: harmonic (omega = 1) and the stiff rope-chain (kRope: omega_max ~ 1.6e3), each
// backwind variant against each reference: 2 methods x 3 k x 3 references x 2 scenes = 36
// cases. For a method with no stability interval (euler, midpoint: |R(i y)| > 1 for all
// y > 0) the measured limit is where its growth reaches the measurement's 1e-3 per step:
// that favours the reference, so a backwind win over it is not an artefact.
// Case: CONFIRMED when the backwind limit is at least kLarger times the reference's (a
// step at least 25 % larger, the neighbour ratio of the `cheapest` search), else REFUTED;
// NOT DECIDED when either search found no stable dt. Claim: combine_cases.
// Theory (imaginary axis, the oscillator and the undamped rope's stiff modes): the
// backwind correction multiplies the distance to its implicit fixed point by (1 + z)/2
// (backwind-euler) or 1 - B(z)/2 (backwind-midpoint), so it converges only for
// |1 + z| < 2, omega h < sqrt 3 (resp. omega h < 1.14): the iterated method is explicit and
// keeps a finite stability interval (by R(z): the condition below), while velocity-verlet
// is stable to omega h = 2. Expected DEPENDS: better than euler and midpoint, worse than
// velocity-verlet. (k = 1 is left out: backwind-euler k = 1 is Heun, R = 1 + z + z^2/2,
// midpoint itself on linear problems, and both k = 1 methods have no interval.)
// On the rope the measured backwind limits lie above the imaginary-axis theory (e.g.
// backwind-euler k = 3 past sqrt 3): past it the stiff modes go wild but stay bounded by the
// springs' nonlinearity, which the measurement (growth, not accuracy) counts as stable.
#include <algorithm>
#include <cmath>

#include "experiments/claims/claim_helpers.h"
#include "experiments/metrics/stability.h"
#include "support/format.h"

namespace solverlab {
namespace {

const std::vector<int> kIterations = {2, 3, 5};
const std::vector<std::string> kBackwind = {"backwind-euler", "backwind-midpoint"};
const std::vector<std::string> kReferences = {"euler", "midpoint", "velocity-verlet"};
const std::vector<std::string> kRope = {"masses=8", "stiffness=1e4"};
constexpr long kSteps = 8000;
constexpr double kLarger = 1.25;

size_t reference_index(const std::string& name) {
  return size_t(std::find(kReferences.begin(), kReferences.end(), name) - kReferences.begin());
}

std::string with_k(const std::string& method, int k) { return method + ":iterations=" + std::to_string(k); }

// The theory's stability interval on the imaginary axis (omega h), 0 when there is none.
double imaginary_axis_limit(const std::string& spec) {
  const auto t = theory_limit(spec, "harmonic", {});
  return t ? t->value : std::nan("");
}

std::string theory_condition() {
  std::string limits;
  for (const auto& m : kBackwind)
    for (int k : kIterations)
      limits += (limits.empty() ? "" : ", ") + m + " k=" + std::to_string(k) + " " +
                format_significant(imaginary_axis_limit(with_k(m, k)), 3);
  return "by R(z) on the imaginary axis the backwind methods are stable up to omega h = " + limits +
         " where euler and midpoint have no interval (" + num(imaginary_axis_limit("euler")) + ", " +
         num(imaginary_axis_limit("midpoint")) + "): larger steps than the explicit methods; velocity-verlet's " +
         num(imaginary_axis_limit("velocity-verlet")) + " is larger than every backwind limit (its corrections "
         "converge only for |1 + z| < 2): not more stable than velocity-verlet";
}

struct Scene {
  std::string name;
  std::vector<std::string> settings;
};

// The measured limit in omega_max dt (NaN when no dt was stable), and how it was bounded.
struct Limit {
  double omega_dt;
  std::string note;
};
Limit measured_limit(const Scene& scene, const std::string& solver) {
  const Stability s = stability({scene.name, scene.settings, solver, kSteps});
  if (!s.omega_max_dt) return {std::nan(""), "no stable dt"};
  return {*s.omega_max_dt, s.no_interval ? " (no interval)" : s.limit_above_search ? " (above search)" : ""};
}

}  // namespace

Claim backwind_more_stable_claim() {
  Claim c;
  c.id = "backwind-more-stable";
  c.slide = "New Idea: Time-Reversed Methods";
  c.quote = "RESULT: Benign, Lossy Errors & MUCH Better stability! … Enables larger timesteps, and … Far more stable!";
  std::string ks;
  for (int k : kIterations) ks += (ks.empty() ? "" : ", ") + std::to_string(k);
  c.statement = "the largest stable dt (the stability measurement over " + std::to_string(kSteps) +
                " steps, in omega_max dt) of backwind-euler and backwind-midpoint with k = " + ks +
                " corrections is at least " + num(kLarger) + "x that of euler, of midpoint and of velocity-verlet, "
                "on harmonic (omega=1) and on rope-chain (" + kRope[0] + ", " + kRope[1] + "): " +
                std::to_string(kBackwind.size() * kIterations.size() * kReferences.size() * 2) + " cases.";
  c.experiment = "stability searches (experiments/metrics/stability.h) per method and scene";
  c.expected = Verdict::depends;
  c.condition = theory_condition();
  c.reasoning = "For y' = lambda y, z = h lambda, backwind-euler's correction maps the distance to backward "
                "Euler's answer by (1 + z)/2, backwind-midpoint's by 1 - B(z)/2, B = 1 - z + z^2/2 (solver "
                "headers): with k corrections R_k = R* + ((1 + z)/2)^k (R_0 - R*), a polynomial, so the method "
                "is explicit with a bounded stability region; on the imaginary axis (undamped oscillation, "
                "the rope's stiff modes) |(1 + iy)/2| < 1 only for y < sqrt 3, and the k-term polynomial's "
                "interval (theory_limit, R(z)) lies between 1 and sqrt 3. Euler (|R|^2 = 1 + y^2) and midpoint "
                "(1 + y^4/4) have none; velocity-verlet's step matrix is stable for y <= 2.";
  c.plot = {"backwind corrections k per step (k = 0: the explicit method it starts from)",
            "largest stable step x highest frequency, omega dt (log scale)", false, true,
            "Largest stable step of the stability measurement (" + std::to_string(kSteps) + " steps) times the "
            "scene's highest frequency, against the number of backwind corrections k per step, per scene. At k = 0 "
            "each backwind line shows the method it starts from (backwind-euler:iterations=0 is euler, "
            "backwind-midpoint:iterations=0 is midpoint), from the euler and midpoint runs; velocity-verlet has "
            "no k and is drawn flat. Each case compares one backwind point (k >= 2) with one reference (the table)."};
  c.solvers = {"backwind-euler", "backwind-midpoint", "euler", "midpoint", "velocity-verlet"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    const std::vector<Scene> scenes = {{"harmonic", {}}, {"rope-chain", kRope}};
    for (const Scene& scene : scenes) {
      std::vector<Limit> refs;
      for (const auto& r : kReferences) {
        refs.push_back(measured_limit(scene, ctx.solver(r)));
        o.evidence.push_back({scene.name + " " + r + " limit" + refs.back().note, refs.back().omega_dt});
      }
      for (const auto& m : kBackwind)
        for (int k : kIterations) {
          const Limit b = measured_limit(scene, ctx.solver(with_k(m, k)));
          o.evidence.push_back({scene.name + " " + m + " k=" + std::to_string(k) + " limit" + b.note, b.omega_dt});
          if (k == kIterations.front())  // k = 0 is the explicit method the backwind one starts from
            o.points.push_back({scene.name + " " + m, 0.0, refs[reference_index(m == "backwind-euler" ? "euler" : "midpoint")].omega_dt});
          o.points.push_back({scene.name + " " + m, double(k), b.omega_dt});
          for (size_t i = 0; i < kReferences.size(); ++i) {
            const double ratio = b.omega_dt / refs[i].omega_dt;
            const Verdict v = std::isfinite(ratio) ? holds_if(ratio >= kLarger) : Verdict::not_decided;
            o.cases.push_back({scene.name + " " + m + " k=" + std::to_string(k) + " vs " + kReferences[i],
                               "stable-step ratio backwind/reference", ratio, v});
          }
        }
      for (double k : {0.0, double(kIterations.back())})
        o.points.push_back({scene.name + " " + kReferences.back(), k, refs.back().omega_dt});
    }
    o.verdict = combine_cases(o.cases);
    o.detail = "the backwind step is at least " + num(kLarger) + "x the reference's";
    for (const auto& r : kReferences) {
      long larger = 0, of = 0;
      for (const auto& k : o.cases)
        if (k.settings.ends_with(" vs " + r)) ++of, larger += k.verdict == Verdict::confirmed;
      o.detail += (r == kReferences.front() ? ": " : "; ") + std::string("against ") + r + " in " +
                  std::to_string(larger) + " of " + std::to_string(of) + " cases";
    }
    return o;
  };
  return c;
}

}  // namespace solverlab
