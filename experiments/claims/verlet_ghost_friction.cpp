// verlet-ghost-friction — Verlet's errors are orderly, plausible losses that resemble
// drag. Measure: velocity-verlet's relative energy error over long horizons on the
// conservative scenes, harmonic (dt=0.1, T=2000, ~318 periods), kepler (e=0.6, dt=2e-3,
// T=50 orbits) and spring-pendulum (dt=2e-3, T=200); the secular trend (mean over the
// last tenth minus the mean over the first tenth, energy_drift()) against the
// oscillation amplitude (the smaller of the first and last tenths); and, as a control that the measure sees drag,
// spring-pendulum with damping=0.01 (a real drag force).
// Threshold: drag-like on a scene when trend < -amplitude. REFUTED when no conservative
// scene is drag-like (and the control is); CONFIRMED when all are; DEPENDS otherwise.
// The fraction of samples with E < E0 (the sign sense of "lossy") is reported too.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

Claim verlet_ghost_friction_claim() {
  Claim c;
  c.id = "verlet-ghost-friction";
  c.slide = "Verlet Integration: A Game Winner!";
  c.quote = "Orderly, plausible losses ('ghost friction')";
  c.statement = "velocity-verlet on harmonic (dt=0.1, T=2000), kepler (e=0.6, dt=2e-3, T=100pi) and "
                "spring-pendulum (dt=2e-3, T=200): the energy error's secular trend (last-tenth "
                "mean - first-tenth mean) is below minus its oscillation amplitude (drag-like).";
  c.experiment = "long velocity-verlet runs; damped spring-pendulum as a drag control";
  c.expected = Verdict::refuted;
  c.reasoning = "Velocity Verlet is symplectic and time-reversible: it conserves a modified "
                "energy H~ = H + O(h^2) over exponentially long times (Hairer, Lubich & Wanner, "
                "Geometric Numerical Integration, IX.8), so on conservative scenes its energy "
                "error oscillates with amplitude O(h^2) and has no secular loss: no ghost friction. "
                "(On harmonic from rest E stays <= E0, since H~ = E - h^2 x^2/8: lossy in sign, "
                "but bounded, not drag.) With a real drag force the loss is the physics.";
  c.plot = {"time as a fraction of the horizon", "relative energy error (E - E0)/|E0|", false, false,
            "Velocity Verlet's energy error over long horizons on the conservative scenes: it "
            "oscillates within a band and does not drift down, unlike the damped control (a real "
            "drag force), which falls steadily. At this scale the conservative curves lie on 0 (their "
            "bands are 1e-5 to 3e-3 wide, see the evidence). Bounded error is not ghost friction."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    struct Run { std::string label, problem; std::vector<std::string> settings; double dt, t_end; };
    const std::vector<Run> runs = {{"harmonic", "harmonic", {}, 0.1, 2000},
                                   {"kepler", "kepler", {}, 2e-3, 100 * M_PI},
                                   {"spring-pendulum", "spring-pendulum", {}, 2e-3, 200},
                                   {"damped spring-pendulum (control)", "spring-pendulum", {"damping=0.01"}, 2e-3, 200}};
    int drag_like = 0;
    bool control = false;
    for (const auto& r : runs) {
      auto p = make_problem(r.problem, r.settings);
      const EnergySeries t = energy_series(*p, "velocity-verlet", r.dt, r.t_end, long(r.t_end / r.dt / 400));
      const EnergyDrift d = energy_drift(t);
      long below = 0;
      for (double e : t.rel) below += e < 0;
      const bool is_drag = !t.failed && d.trend < -d.amplitude;
      o.evidence.push_back({r.label + " trend", d.trend});
      o.evidence.push_back({r.label + " amplitude", d.amplitude});
      o.evidence.push_back({r.label + " fraction E<E0", double(below) / double(t.rel.size())});
      std::vector<double> frac;
      for (double x : t.t) frac.push_back(x / r.t_end);
      if (r.settings.empty()) drag_like += is_drag;
      else control = is_drag;
      add_series(o, r.label, frac, t.rel);
    }
    if (!control) o.verdict = Verdict::not_decided;  // the measure cannot see drag: say so
    else o.verdict = drag_like == 0 ? Verdict::refuted : drag_like == 3 ? Verdict::confirmed : Verdict::depends;
    o.detail = std::to_string(drag_like) + " of 3 conservative scenes drag-like; control " +
               (control ? "drag-like" : "NOT drag-like");
    return o;
  };
  return c;
}

}  // namespace solverlab
