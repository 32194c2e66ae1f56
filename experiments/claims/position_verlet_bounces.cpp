// position-verlet-bounces — the state-space (position) Verlet ignores velocities, so
// simple velocity-reversing wall bounces won't work with it. Range (bounce_claims.h):
// dt = 1e-3 .. 1/60 s, e = 0.8 and 0.5, both contact modes (both bounce by changing the
// velocity: after the step, or at the crossing). The solver keeps its previous positions
// across a bounce as the course's does (solvers/position_verlet.cpp).
// A case's bounce works when it meets what velocity Verlet meets (velocity-verlet-bounces):
// apex after the first impact within kTol of e^2 h and vx after the wall within kTol of
// -e vx0. Case: CONFIRMED (the bounce fails) when it does not; REFUTED when it works.
// The claim: the common verdict; DEPENDS when the cases split exactly by contact mode
// (the derived condition: what differs is the contact handling, not the integrator);
// NOT DECIDED when they split otherwise.
#include <cmath>

#include "experiments/claims/bounce_claims.h"

namespace solverlab {
namespace {
constexpr double kTol = 0.05;
}  // namespace

Claim position_verlet_bounces_claim() {
  Claim c;
  c.id = "position-verlet-bounces";
  c.slide = "State-Space Verlet? (4)";
  c.quote = "UH OH. Simple wall constraints 'bounce' by velocity-change!! That just won't work "
            "for our State-Space Verlet solver..";
  c.statement = "bouncing-ball (h=1, vx0=0.7), position-verlet, dt=" + num_list(kBounceDts) + ", e=" +
                num_list(kBounceRestitutions) + ", T=" + num(kBounceT) + ", contact=course and event: in every "
                "case the apex after the first impact is off by more than " + num(100 * kTol) + "% of e^2 h, or "
                "vx after the wall by more than " + num(100 * kTol) + "% of -e vx0 (the bounce fails).";
  c.experiment = "bouncing-ball runs over dt and e in both contact modes";
  c.expected = Verdict::depends;
  c.condition = "fails whenever the solver keeps its previous positions across the bounce, as the "
                "course's does (contact=course: the repair after the step); works when the bounce "
                "restarts the integrator from the repaired state (contact=event: the split step "
                "restarts it, and start=extrapolate rebuilds s0 from the reversed velocity, the "
                "'quadratic extrapolation, backwards' of State-Space Verlet (6)): the restart makes it bounce";
  c.reasoning = "q2 = 2 q1 - q0 + h^2 a1 never reads v: after the constraint reverses v, the "
                "implied velocity (q1 - q0)/h still points into the floor, so the ball is pushed "
                "back in, the constraint fires again each step, and it ends lying on the floor; a "
                "wall reverses vx in the state only, and the next step's (q1 - q0)/h carries the "
                "ball on into the wall, whatever dt and e. The velocity is read only where the solver is "
                "started: at t = 0, and in this harness after every step split by a contact "
                "(contact=event), so there the reversed velocity reaches s0 and the bounce works.";
  c.plot = {"time t (s)", "height y (m)", false, false,
            "Height of the bouncing ball under the state-space (position) Verlet next to "
            "velocity Verlet (e = 0.8, dt = 1e-3, contact=course): position Verlet's update never "
            "reads the velocity, so the repair's reversed velocity does not reach it."};
  c.solvers = {"position-verlet", "velocity-verlet"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    for (const char* contact : {"course", "event"})
      for (double e : kBounceRestitutions)
        for (double dt : kBounceDts) {
          const BounceFigures f = bounce_figures(ctx.solver("position-verlet"), dt, e, contact);
          const std::string at = std::string("contact=") + contact + " e=" + num(e) + " dt=" + num(dt);
          if (e == 0.8 && dt == 1e-3 && std::string(contact) == "course") {
            add_series(o, "position-verlet", f.record.t, f.record.y);
            const BounceFigures vv = bounce_figures(ctx.solver("velocity-verlet"), dt, e, contact);
            add_series(o, "velocity-verlet", vv.record.t, vv.record.y);
          }
          const bool works = std::abs(f.apex_ratio - 1) < kTol && std::abs(f.vx_ratio - 1) < kTol;
          o.evidence.push_back({at + " vx after wall / (-e vx0)", f.vx_ratio});
          o.cases.push_back({at, "apex / (e^2 h)", f.apex_ratio, works ? Verdict::refuted : Verdict::confirmed});
        }
    o.verdict = combine_cases(o.cases);
    bool by_mode = true;  // every contact=course case fails, every contact=event case works
    for (const auto& k : o.cases)
      by_mode = by_mode && (k.settings.find("contact=course") == 0) == (k.verdict == Verdict::confirmed);
    if (o.verdict == Verdict::depends && !by_mode) o.verdict = Verdict::not_decided;
    o.detail = o.verdict == Verdict::confirmed ? "the reversed velocity was ignored: the bounce failed in every case"
               : by_mode ? "the bounce failed in every contact=course case and worked in every contact=event case"
                         : "the bounce worked at " + cases_with(o.cases, Verdict::refuted);
    return o;
  };
  return c;
}

}  // namespace solverlab
