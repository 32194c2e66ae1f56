// velocity-verlet-bounces — velocity Verlet computes and responds to velocities, so
// velocity-reversing bounces work with it. Measure (bounce_claims.h): the bouncing
// ball with velocity-verlet at dt = 1e-3 over 1.5 s. Threshold: CONFIRMED when the apex
// after the first impact is within 5 % of e^2 h, there are exactly the 2 floor impacts of
// the exact solution, and vx after the wall is within 5 % of -e vx0; REFUTED otherwise.
#include <cmath>

#include "experiments/claims/bounce_claims.h"

namespace solverlab {

Claim velocity_verlet_bounces_claim() {
  Claim c;
  c.id = "velocity-verlet-bounces";
  c.slide = "State Space Verlet? (7)";
  c.quote = "computes & responds properly to velocity values s1.vel and s2.vel";
  c.statement = "bouncing-ball (defaults, contact=course), velocity-verlet, dt=1e-3, T=1.5: apex "
                "after the first impact within 5% of e^2 h, exactly 2 floor impacts, vx after the "
                "wall within 5% of -e vx0.";
  c.experiment = "one bouncing-ball run";
  c.expected = Verdict::confirmed;
  c.reasoning = "Velocity Verlet carries v in the state and reads it each step (q2 = q1 + h v1 + "
                "(h^2/2) a1), so a constraint that reverses v changes the next step: the ball "
                "rises again with speed e |v|, to within O(dt) of the exact e^2 h.";
  c.plot = {"time t (s)", "height y (m)", false, false,
            "Height of the bouncing ball under velocity Verlet: after each impact the ball "
            "rises again, to e^2 = 0.64 of the previous height, as the exact solution does."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    const BounceFigures f = bounce_figures("velocity-verlet");
    add_series(o, "velocity-verlet", f.record.t, f.record.y);
    o.evidence = {{"apex after first impact / (e^2 h)", f.apex_ratio},
                  {"floor impacts (exact 2)", double(f.floor_contacts)},
                  {"vx after wall / (-e vx0)", f.vx_ratio}};
    const bool works = std::abs(f.apex_ratio - 1) < 0.05 && f.floor_contacts == 2 &&
                       std::abs(f.vx_ratio - 1) < 0.05;
    o.verdict = holds_if(works);
    o.detail = works ? "the ball bounces off floor and wall as the exact solution does"
                     : "a bounce went wrong";
    return o;
  };
  return c;
}

}  // namespace solverlab
