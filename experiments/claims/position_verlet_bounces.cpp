// position-verlet-bounces — the state-space (position) Verlet ignores velocities, so
// simple velocity-reversing wall bounces won't work with it. Measure (bounce_claims.h):
// the bouncing ball with position-verlet at dt = 1e-3 over 1.5 s; the solver keeps its
// previous positions across a bounce as the course's does (solvers/position_verlet.cpp).
// Threshold: CONFIRMED (bounces fail) when the apex after the first impact is below
// 10 % of e^2 h or vx after the wall is off by more than 50 % of -e vx0; REFUTED when both
// are within 5 % (the bounces worked).
#include <cmath>

#include "experiments/claims/bounce_claims.h"

namespace solverlab {

Claim position_verlet_bounces_claim() {
  Claim c;
  c.id = "position-verlet-bounces";
  c.slide = "State-Space Verlet? (4)";
  c.quote = "UH OH. Simple wall constraints 'bounce' by velocity-change!! That just won't work "
            "for our State-Space Verlet solver..";
  c.statement = "bouncing-ball (defaults, contact=course), position-verlet, dt=1e-3, T=1.5: the "
                "apex after the first impact is below 10% of e^2 h, or vx after the wall is off "
                "by more than 50% of -e vx0.";
  c.experiment = "one bouncing-ball run";
  c.expected = Verdict::confirmed;
  c.reasoning = "q2 = 2 q1 - q0 + h^2 a1 never reads v: after the constraint reverses v, the "
                "implied velocity (q1 - q0)/h still points into the floor, so the ball is pushed "
                "back in, the constraint fires again each step, and it ends lying on the floor.";
  c.plot = {"time t (s)", "height y (m)", false, false,
            "Height of the bouncing ball under the state-space (position) Verlet next to "
            "velocity Verlet: the velocity reversal is ignored, and the ball never rises "
            "after its first impact."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    const BounceFigures f = bounce_figures("position-verlet");
    const BounceFigures vv = bounce_figures("velocity-verlet");
    add_series(o, "position-verlet", f.record.t, f.record.y);
    add_series(o, "velocity-verlet", vv.record.t, vv.record.y);
    o.evidence = {{"apex after first impact / (e^2 h)", f.apex_ratio},
                  {"floor impacts (exact 2)", double(f.floor_contacts)},
                  {"vx after wall / (-e vx0)", f.vx_ratio}};
    const bool fails = f.apex_ratio < 0.1 || std::abs(f.vx_ratio - 1) > 0.5;
    const bool works = std::abs(f.apex_ratio - 1) < 0.05 && std::abs(f.vx_ratio - 1) < 0.05;
    o.verdict = fails ? Verdict::confirmed : works ? Verdict::refuted : Verdict::depends;
    o.detail = fails ? "the reversed velocity was ignored: the bounce failed" : "the bounce worked";
    return o;
  };
  return c;
}

}  // namespace solverlab
