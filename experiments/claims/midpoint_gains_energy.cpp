// midpoint-gains-energy — midpoint has less error than Euler but still gains energy.
// Measure: global error at T of `midpoint` and `euler` at the same dt, and midpoint's
// signed relative energy change (E(T) - E0)/|E0|, on harmonic (dt=0.05, T=20), kepler
// (e=0.6, dt=1e-3, T=2 pi) and spring-pendulum (dt=1e-3, T=20).
// Threshold: CONFIRMED when on every scene midpoint's error is below Euler's / 10 and
// its energy change is > 0 (and, on harmonic, within 10 % of the theory's
// (1 + (omega h)^4/4)^N - 1); REFUTED otherwise.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

Claim midpoint_gains_energy_claim() {
  Claim c;
  c.id = "midpoint-gains-energy";
  c.slide = "LIST of Better-&-Better Solvers(1)";
  c.quote = "Method 2: 'Midpoint' (aka Runge-Kutta RK2) less error; still gains energy";
  c.statement = "On harmonic (dt=0.05, T=20), kepler (e=0.6, dt=1e-3, T=2pi) and spring-pendulum "
                "(dt=1e-3, T=20): midpoint's global error < euler's/10 at the same dt and its "
                "energy change (E(T)-E0)/|E0| > 0; on harmonic within 10% of (1+(omega h)^4/4)^N - 1.";
  c.experiment = "one midpoint and one euler run per scene";
  c.expected = Verdict::confirmed;
  c.reasoning = "Midpoint is second order (R = 1 + z + z^2/2), so its error is O(h^2) against "
                "Euler's O(h). On the oscillator |R(i omega h)|^2 = (1 - y^2/2)^2 + y^2 = 1 + y^4/4 "
                "(y = omega h) > 1: a gain every step, far smaller than Euler's 1 + y^2.";
  c.plot = {"time t (time units)", "relative energy change (E - E0)/|E0|", false, false,
            "Midpoint's energy against time on the three scenes. It rises slowly but steadily "
            "on every one: less error than Euler, still a gain."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    struct Run { const char* problem; double dt, t_end; };
    bool holds = true;
    for (Run r : {Run{"harmonic", 0.05, 20}, Run{"kepler", 1e-3, 2 * M_PI}, Run{"spring-pendulum", 1e-3, 20}}) {
      const std::string name = r.problem;
      const double e_mid = global_error(name, {}, "midpoint", r.dt, r.t_end);
      const double e_euler = global_error(name, {}, "euler", r.dt, r.t_end);
      auto p = make_problem(name);
      const EnergySeries t = energy_series(*p, "midpoint", r.dt, r.t_end, long(r.t_end / r.dt / 100));
      add_series(o, name, t.t, t.rel);
      o.evidence.push_back({name + " midpoint error", e_mid});
      o.evidence.push_back({name + " euler error", e_euler});
      o.evidence.push_back({name + " midpoint energy change", t.final_rel});
      holds = holds && e_mid < e_euler / 10 && !t.failed && t.final_rel > 0;
      if (name == "harmonic") {
        const double y = r.dt, theory = std::pow(1 + std::pow(y, 4) / 4, double(t.steps)) - 1;
        o.evidence.push_back({"harmonic theory energy change", theory});
        holds = holds && std::abs(t.final_rel / theory - 1) < 0.1;
      }
    }
    o.verdict = holds_if(holds);
    o.detail = holds ? "less error than Euler and a steady energy gain on every scene"
                     : "some scene broke the statement";
    return o;
  };
  return c;
}

}  // namespace solverlab
