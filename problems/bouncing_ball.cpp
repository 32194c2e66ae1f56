// bouncing-ball: a point ball of unit mass in the box -w <= x <= w, y >= 0, under gravity g
// and optional air drag, quadratic (force -c_d |v| v) and linear (force -k v):
//   x'' = -(c_d |v| + k) vx,   y'' = -g - (c_d |v| + k) vy      (y'' = 0 while resting)
// State s = [x, y, vx, vy] (s = [q; v], position_count 2). Units: m, s (g in m/s^2).
// Starts at (0, height) with velocity (vx0, 0). Energy E = |v|^2/2 + g y (per unit mass).
// Constraints, as the course's doConstraints (notes, "Constraint Objects: Walls"): a wall
// or the floor reverses the normal velocity times e only when the ball is past it AND
// moving further out (the velocity-sign test: one reversal per excursion, a slow ball may
// need several steps to come back). The position is put back by reflecting the overshoot
// scaled by e (where a ball that crossed tau before the step's end would be after an exact
// bounce, to first order in tau); clamping would drop that height.
// Resting (Zeno): a floor bounce with outgoing speed below rest_speed leaves the ball at
// rest on the floor, y = 0 and vy = 0 exactly. f treats y <= 0 with vy == 0 as resting and
// gives y'' = 0 there (the floor's normal force balances gravity), so every solver keeps
// the rest state exactly instead of sinking and re-bouncing. The ball still slides in x
// (frictionless floor) and bounces off the walls.
// contact=course repairs s2 after the step; contact=event makes the loop bisect the step
// for the crossing (experiments/simulation.cpp) and bounce there.
// Exact solution with linear drag only (c_d = 0, k >= 0): the flights of problems/ball_flight.h,
// impact times by root-finding, x(t) = x0 + vx (1 - e^(-k t))/k between the walls.
// Drag-free (k = 0 too): impacts at t_k = t0 (1 + e - 2 e^k)/(1 - e), t0 = sqrt(2 h/g),
// with outgoing speed e^k g t0, parabolas between; rest after the first impact slower than
// rest_speed (after t_inf = t0 (1 + e)/(1 - e) when rest_speed = 0). x is piecewise linear,
// reflected at the walls with speed times e.
#include <cmath>
#include <limits>

#include "problems/ball_flight.h"
#include "problems/problem.h"

namespace solverlab {
namespace {

class BouncingBall final : public Problem {
 public:
  explicit BouncingBall(const Parameters& p)
      : Problem(p),
        g_(p.get("gravity")),
        h_(p.get("height")),
        vx0_(p.get("vx0")),
        e_(p.get("restitution")),
        cd_(p.get("drag")),
        k_(p.get("linear_drag")),
        w_(p.get("half_width")),
        rest_speed_(p.get("rest_speed")),
        event_(p.get_choice("contact") == "event") {
    if (k_ > 0) impacts_ = ball_impacts({g_, k_}, h_, e_, rest_speed_, INFINITY);
  }

  std::string name() const override { return "bouncing-ball"; }
  std::vector<std::string> component_names() const override { return {"x", "y", "vx", "vy"}; }
  int dim() const override { return 4; }
  State initial_state() const override { return State{{0.0, h_, vx0_, 0.0}}; }

  int position_count() const override { return 2; }
  bool forces_depend_on_velocity() const override { return cd_ > 0 || k_ > 0; }
  void acceleration(double, ConstVector q, ConstVector v, Vector a) const override {
    const double speed = std::hypot(v[0], v[1]);
    const bool resting = q[1] <= 0 && v[1] == 0;
    a[0] = -(cd_ * speed + k_) * v[0];
    a[1] = (resting ? 0.0 : -g_) - (cd_ * speed + k_) * v[1];
  }
  void f(double t, const State& s, State& sdot) const override {
    sdot.head<2>() = s.tail<2>();
    acceleration(t, s.head<2>(), s.tail<2>(), sdot.tail<2>());
  }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    return 0.5 * (s[2] * s[2] + s[3] * s[3]) + g_ * s[1];
  }
  double energy_scale(const State& s0) const override {
    const double e0 = std::abs(energy(s0));
    return e0 > 0 ? e0 : 1.0;  // a ball at rest on the floor: any scale will do
  }

  // d(-c_d |v| v - k v)/dv = -c_d (|v| I + v v^T/|v|) - k I; nothing depends on q (away from rest).
  bool has_jacobian() const override { return true; }
  void jacobian(double, const State& s, Eigen::MatrixXd& J) const override {
    J.setZero(4, 4);
    J(0, 2) = J(1, 3) = 1;
    J(2, 2) = J(3, 3) = -k_;
    const double vx = s[2], vy = s[3], speed = std::hypot(vx, vy);
    if (cd_ == 0 || speed == 0) return;
    J(2, 2) -= cd_ * (speed + vx * vx / speed);
    J(2, 3) = J(3, 2) = -cd_ * vx * vy / speed;
    J(3, 3) -= cd_ * (speed + vy * vy / speed);
  }

  bool has_constraints() const override { return true; }
  // The floor y = 0 and the walls x = -w and x = +w, which do_constraints reflects off.
  std::vector<ContactPlane> contact_planes() const override {
    return {{"floor", {0, 0}, {0, 1}}, {"wall", {-w_, 0}, {1, 0}}, {"wall", {w_, 0}, {-1, 0}}};
  }
  bool event_contacts() const override { return event_; }
  bool do_constraints(double t, State& s, std::vector<ContactEvent>* events) const override {
    bool changed = false;
    auto record = [&](const char* kind) {
      changed = true;
      if (events) events->push_back({kind, t, s});
    };
    if (s[0] > w_ && s[2] > 0) {
      s[0] = w_ - e_ * (s[0] - w_), s[2] = -e_ * s[2];
      record("wall");
    } else if (s[0] < -w_ && s[2] < 0) {
      s[0] = -w_ + e_ * (-w_ - s[0]), s[2] = -e_ * s[2];
      record("wall");
    }
    if (s[1] < 0 && s[3] < 0) {
      s[1] = -e_ * s[1], s[3] = -e_ * s[3];
      if (s[3] < rest_speed_) s[1] = 0, s[3] = 0;
      record("floor");
    }
    return changed;
  }
  double boundary_distance(const State& s) const override {
    double d = std::numeric_limits<double>::infinity();
    if (s[2] > 0) d = std::min(d, w_ - s[0]);
    if (s[2] < 0) d = std::min(d, s[0] + w_);
    if (s[3] < 0) d = std::min(d, s[1]);
    return d;
  }

  bool has_exact() const override { return cd_ == 0; }
  void exact(double t, State& s) const override {
    s.resize(4);
    exact_x(t, s[0], s[2]);
    exact_y(t, s[1], s[3]);
  }

  std::string time_unit() const override { return "s"; }  // SI: metres, kilograms, seconds
  std::string notes() const override {
    return "A ball in the box -w <= x <= w, y >= 0 under gravity (and drag c_d|v|v + k v; exact\n"
           "with k alone: impact times are roots of the closed-form flight). Bounces\n"
           "use the course's velocity-sign test (reverse v_n times e only when past a wall AND\n"
           "moving further out) and reflect the overshoot scaled by e. contact=course repairs\n"
           "the state after each step; contact=event bisects the step to bounce at the crossing.\n"
           "A floor bounce slower than rest_speed leaves the ball resting (y = vy = 0, no\n"
           "gravity while resting), instead of bouncing forever (impacts accumulate at\n"
           "t_inf = t0 (1+e)/(1-e), t0 = sqrt(2 h/g)). `run --contacts FILE` lists the bounces.\n"
           "Multistep solvers restart after each bounce; position-verlet sees only positions.";
  }

 private:
  // Vertical motion: flight k (k = 0 the drop) starts at impact time T_k with speed u_k.
  void exact_y(double t, double& y, double& vy) const {
    if (k_ > 0) return exact_y_with_drag(t, y, vy);
    const double t0 = std::sqrt(2 * h_ / g_), u1 = e_ * g_ * t0;
    if (t <= t0) {
      y = h_ - 0.5 * g_ * t * t, vy = -g_ * t;
      return;
    }
    // Index k of the last impact at or before t, from the closed form (e < 1) or
    // t_k = t0 (2k - 1) (e = 1), then corrected by one either way against rounding.
    auto impact = [&](double k) {
      return e_ < 1 ? t0 * (1 + e_ - 2 * std::pow(e_, k)) / (1 - e_) : t0 * (2 * k - 1);
    };
    double k;
    if (e_ == 0) {
      k = 1;
    } else if (e_ < 1) {
      const double arg = (1 + e_ - t * (1 - e_) / t0) / 2;  // e^k at t
      k = arg > 0 ? std::max(1.0, std::floor(std::log(arg) / std::log(e_))) : INFINITY;
    } else {
      k = std::floor((t / t0 + 1) / 2);
    }
    if (std::isfinite(k)) {
      while (k > 1 && impact(k) > t) --k;
      while (impact(k + 1) <= t) ++k;
    }
    // Resting: the first impact whose outgoing speed e^j g t0 is below rest_speed, or t_inf.
    double rest_k = INFINITY;
    if (u1 < rest_speed_) rest_k = 1;
    else if (e_ > 0 && e_ < 1 && rest_speed_ > 0)
      rest_k = std::ceil(std::log(rest_speed_ / (g_ * t0)) / std::log(e_) + 1e-12);
    if (!std::isfinite(k) || k >= rest_k) {
      y = 0, vy = 0;
      return;
    }
    const double u = std::pow(e_, k) * g_ * t0, tau = t - impact(k);
    y = u * tau - 0.5 * g_ * tau * tau, vy = u - g_ * tau;
  }
  // With linear drag: the flight after the last impact before t (or the drop).
  void exact_y_with_drag(double t, double& y, double& vy) const {
    const LinearDragFlight flight{g_, k_};
    double y0 = h_, v0 = 0, start = 0;
    for (const BallImpact& i : impacts_) {
      if (i.t > t) break;
      if (i.rests) {
        y = 0, vy = 0;
        return;
      }
      y0 = 0, v0 = i.speed_out, start = i.t;
    }
    y = flight.height(y0, v0, t - start), vy = flight.velocity(v0, t - start);
  }
  // Horizontal motion: x0 + vx (1 - e^(-k tau))/k between the walls (straight lines when k = 0),
  // speed times e at each wall; a wall reached when k D / vx < 1, D its distance.
  void exact_x(double t, double& x, double& vx) const {
    x = 0, vx = vx0_;
    double left = t;
    for (int hits = 0; hits < 100000 && vx != 0; ++hits) {
      const double distance = ((vx > 0 ? w_ : -w_) - x) / vx;  // > 0: time to the wall when k = 0
      const double reach = 1 - k_ * distance;
      if (reach <= 0) break;
      const double to_wall = k_ == 0 ? distance : -std::log(reach) / k_;
      if (to_wall > left) break;
      left -= to_wall;
      x = vx > 0 ? w_ : -w_, vx = -e_ * vx * std::exp(-k_ * to_wall);
    }
    x += vx * (k_ == 0 ? left : -std::expm1(-k_ * left) / k_), vx *= std::exp(-k_ * left);
  }

  double g_, h_, vx0_, e_, cd_, k_, w_, rest_speed_;
  bool event_;
  std::vector<BallImpact> impacts_;  // with linear drag: every impact of the exact law
};

}  // namespace

ProblemEntry bouncing_ball_problem() {
  return {"bouncing-ball", "ball in a box under gravity, restitution e (exact when drag=0)",
          [] {
            Parameters p;
            p.real("gravity", 9.81, 0, 1e4, "m/s^2", "gravitational acceleration g").min_open =
                true;
            p.real("height", 1, 0, 1e6, "m", "initial height above the floor");
            p.real("vx0", 0.7, -1e6, 1e6, "m/s", "initial horizontal velocity");
            p.real("restitution", 0.8, 0, 1, "", "coefficient of restitution e in [0, 1]");
            p.real("drag", 0, 0, 1e6, "1/m", "quadratic drag c_d (force -c_d |v| v, unit mass)");
            p.real("linear_drag", 0, 0, 1e6, "1/s", "linear drag k (force -k v, unit mass; exact with drag=0)");
            p.real("half_width", 1, 0, 1e6, "m", "walls at x = -w and x = +w").min_open = true;
            p.real("rest_speed", 0.05, 0, 1e6, "m/s",
                   "a floor bounce slower than this comes to rest (0.05 m/s: a hop of "
                   "2*0.05/g ~ 10 ms, ~10 steps at dt = 1e-3)");
            p.choice("contact", {"course", "event"},
                     "course: repair s2 after the step; event: bounce at the crossing time");
            return p;
          },
          [](const Parameters& p) { return std::make_unique<BouncingBall>(p); }};
}

}  // namespace solverlab
