// velocity-sign-test — the bouncing ball needs the velocity-sign test: without it a
// decelerating particle can be reversed twice and stick in the wall.
// The two arms differ only in the constraint rule. A test-only wrapper around the
// bouncing-ball problem (same physics: f, energy, everything delegated) replaces its
// doConstraints by the course's Week-1 floor rule, which repairs the velocity only
// (v_y <- -e v_y, the position is left where the step put it):
//   with the test:    bounce when y < 0 AND v_y < 0   (the course's rule)
//   without the test: bounce whenever y < 0
// Run: drop from 1 m, e = 0.5, rest_speed = 0, no walls in reach (vx0 = 0), velocity-verlet,
// dt = 0.01, T = 3 s. Measure: the apex after the first floor contact (exact e^2 h = 0.25 m)
// and the time spent below the floor.
// Threshold: CONFIRMED when with the test the ball comes back out (apex after the first
// contact > e^2 h / 2; below e^2 h by the overshoot depth the velocity-only repair leaves)
// and without it the ball never rises above the floor again (apex <= 0); REFUTED otherwise.
#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {

class NaiveFloor final : public Problem {
 public:
  NaiveFloor(std::unique_ptr<Problem> ball, bool sign_test)
      : Problem(ball->parameters()), ball_(std::move(ball)), sign_test_(sign_test),
        e_(ball_->parameters().get("restitution")) {}
  std::string name() const override { return ball_->name(); }
  std::vector<std::string> component_names() const override { return ball_->component_names(); }
  int dim() const override { return ball_->dim(); }
  State initial_state() const override { return ball_->initial_state(); }
  void f(double t, const State& s, State& sdot) const override { ball_->f(t, s, sdot); }
  int position_count() const override { return ball_->position_count(); }
  void acceleration(double t, ConstVector q, ConstVector v, Vector a) const override {
    ball_->acceleration(t, q, v, a);
  }
  bool has_energy() const override { return true; }
  double energy(const State& s) const override { return ball_->energy(s); }
  double energy_scale(const State& s0) const override { return ball_->energy_scale(s0); }
  bool has_constraints() const override { return true; }
  bool do_constraints(double t, State& s, std::vector<ContactEvent>* events) const override {
    if (!(s[1] < 0 && (!sign_test_ || s[3] < 0))) return false;
    s[3] = -e_ * s[3];
    if (events) events->push_back({"floor", t, s});
    return true;
  }

 private:
  std::unique_ptr<Problem> ball_;
  bool sign_test_;
  double e_;
};

}  // namespace

Claim velocity_sign_test_claim() {
  Claim c;
  c.id = "velocity-sign-test";
  c.slide = "Constraint Objects: Walls";
  c.quote = "did particle P hit the wall, AND is it moving further into the wall? if both true → "
            "reverse velocity";
  c.statement = "bouncing-ball (h=1, e=0.5, vx0=0, rest_speed=0), velocity-only floor repair, "
                "velocity-verlet, dt=0.01, T=3: with the sign test the apex after the first "
                "contact is > e^2 h/2; without it the ball never rises above the floor again (apex <= 0).";
  c.experiment = "two runs of a test-only bouncing-ball wrapper that differ only in the sign test";
  c.expected = Verdict::confirmed;
  c.reasoning = "A ball that ends a step a depth d below the floor moving at v leaves it within a "
                "step only if e v dt > d. Otherwise it is still below after one step, now moving "
                "out; without the sign test the rule fires again and reverses it back in, and it "
                "alternates forever, losing speed by e each time: stuck in the wall. With the test "
                "it only fires again once gravity has turned the ball back inward.";
  c.plot = {"time t (s)", "height y (m)", false, false,
            "The ball dropped from 1 m with a velocity-only floor repair, with and without the "
            "velocity-sign test. With it the ball comes back out and bounces; without it, "
            "reversed twice, it stays inside the floor (y < 0). Once the bounces die out both sink "
            "slowly: a velocity-only repair never restores the position (why bouncing-ball also "
            "reflects the overshoot)."};
  c.decide = [](const ClaimContext&) {
    Observation o;
    const std::vector<std::string> settings = {"restitution=0.5", "vx0=0", "rest_speed=0"};
    double apex[2];
    double below[2];
    for (bool test : {true, false}) {
      NaiveFloor p(make_problem("bouncing-ball", settings), test);
      const BounceRecord b = bounce_record(p, "velocity-verlet", 0.01, 3, 1);
      apex[test] = b.apex_after_first;
      below[test] = double(b.steps_below_floor) / double(b.t.size());
      add_series(o, test ? "with the sign test" : "without the sign test", b.t, b.y);
    }
    o.evidence = {{"apex with test / (e^2 h)", apex[1] / 0.25}, {"apex without test (m)", apex[0]},
                  {"fraction below floor with test", below[1]},
                  {"fraction below floor without test", below[0]}};
    const bool with_ok = apex[1] > 0.25 / 2;
    const bool without_stuck = apex[0] <= 0;
    o.verdict = holds_if(with_ok && without_stuck);
    o.detail = without_stuck ? "without the test the ball stuck in the floor" : "the ball did not stick";
    return o;
  };
  return c;
}

}  // namespace solverlab
