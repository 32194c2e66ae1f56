// velocity-verlet-bounces — velocity Verlet computes and responds to velocities, so
// velocity-reversing bounces work with it. Range (bounce_claims.h): dt = 1e-3 .. 1/60 s,
// e = 0.8 and 0.5, both contact modes.
// The claim is about the integrator, so it is decided by contact=event runs (the bounce
// happens at the crossing: what is left is the integrator's): a case is CONFIRMED when
// the apex after the first impact is within kTol of e^2 h, the first two impact times
// within kTol t0 of the exact ones and vx after the wall within kTol of -e vx0; REFUTED
// otherwise. The same figures with contact=course are reported beside them: their extra
// error (apex up to ~15 % high at dt = 1/60) belongs to the course's after-the-step
// repair, which reflects the overshoot, not to velocity Verlet.
#include <cmath>

#include "experiments/claims/bounce_claims.h"

namespace solverlab {
namespace {
constexpr double kTol = 0.05;
}  // namespace

Claim velocity_verlet_bounces_claim() {
  Claim c;
  c.id = "velocity-verlet-bounces";
  c.slide = "State Space Verlet? (7)";
  c.quote = "computes & responds properly to velocity values s1.vel and s2.vel";
  c.statement = "bouncing-ball (h=1, vx0=0.7), velocity-verlet, dt=" + num_list(kBounceDts) + ", e=" +
                num_list(kBounceRestitutions) + ", T=" + num(kBounceT) + ", contact=event (the integrator's "
                "share): apex after the first impact within " + num(100 * kTol) + "% of e^2 h, the first two "
                "impact times within " + num(100 * kTol) + "% of t0 of the exact ones, vx after the wall within " +
                num(100 * kTol) + "% of -e vx0, in every case; contact=course reported as the repair's share.";
  c.experiment = "bouncing-ball runs over dt and e in both contact modes";
  c.expected = Verdict::confirmed;
  c.reasoning = "Velocity Verlet carries v in the state and reads it each step (q2 = q1 + h v1 + "
                "(h^2/2) a1), so a constraint that reverses v changes the next step: the ball "
                "rises again with speed e |v|. Between impacts gravity is constant and Verlet is "
                "exact for quadratic motion, so with the bounce placed at the crossing (contact=event) "
                "the apex is exact up to the bisection tolerance; the course's repair after the step "
                "adds an O(dt) error of its own.";
  c.plot = {"time t (s)", "height y (m)", false, false,
            "Height of the bouncing ball under velocity Verlet (e = 0.8, dt = 1e-3): after each "
            "impact the ball rises again, to e^2 = 0.64 of the previous height, as the exact solution does."};
  c.solvers = {"velocity-verlet"};
  c.decide = [](const ClaimContext& ctx) {
    Observation o;
    double worst_course = 0;
    for (double e : kBounceRestitutions)
      for (double dt : kBounceDts) {
        const BounceFigures f = bounce_figures(ctx.solver("velocity-verlet"), dt, e, "event");
        const BounceFigures course = bounce_figures(ctx.solver("velocity-verlet"), dt, e, "course");
        if (e == 0.8 && dt == 1e-3) add_series(o, "velocity-verlet", f.record.t, f.record.y);
        const std::string at = "e=" + num(e) + " dt=" + num(dt);
        const bool works = std::abs(f.apex_ratio - 1) < kTol && f.time_error < kTol && std::abs(f.vx_ratio - 1) < kTol;
        o.cases.push_back({at + " contact=event", "apex / (e^2 h)", f.apex_ratio,
                           holds_if(works)});
        o.evidence.push_back({at + " impact time error / t0 (event)", f.time_error});
        o.evidence.push_back({at + " apex / (e^2 h) with contact=course (the repair's share)", course.apex_ratio});
        worst_course = std::max(worst_course, std::abs(course.apex_ratio - 1));
      }
    o.verdict = combine_cases(o.cases);
    o.detail = (o.verdict == Verdict::confirmed ? "with the bounce at the crossing the ball bounces as the exact "
                                                  "solution does in every case"
                                                : "a bounce went wrong at " + cases_with(o.cases, Verdict::refuted)) +
               "; contact=course's apex is off by up to " + num(std::round(1000 * worst_course) / 10) +
               "%, the repair's share";
    return o;
  };
  return c;
}

}  // namespace solverlab
