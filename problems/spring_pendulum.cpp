// spring-pendulum: the elastic ("swinging spring") pendulum. A bob of mass m hangs from a
// pivot at the origin on a massless spring (stiffness k, rest length L0); y points up.
//   m r'' = -k (|r| - L0) r/|r| - m g y_hat - c v
// State s = [x, y, vx, vy] (s = [q; v], position_count 2). Units: SI-like (kg, N/m, m,
// m/s^2, kg/s, rad). Start at rest at r = (L0 + stretch0)(sin theta0, -cos theta0).
// Energy E = m|v|^2/2 + k(|r| - L0)^2/2 + m g y, conserved when c = 0 (dE/dt = -c|v|^2).
// No closed form: its truth comes from the references. Near k = 4 m g / L0 the spring
// (sqrt(k/m)) and swing (sqrt(g/l)) frequencies are in 2:1 resonance and energy sloshes
// between them (Lynch, "The swinging spring", Weather 57 (2002); Vitt & Gorelik 1933).
#include <cmath>
#include <numbers>

#include "problems/problem.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {
namespace {

class SpringPendulum final : public Problem {
 public:
  explicit SpringPendulum(const Parameters& p)
      : Problem(p),
        m_(p.get("mass")),
        k_(p.get("stiffness")),
        L0_(p.get("rest_length")),
        g_(p.get("gravity")),
        theta0_(p.get("theta0")),
        stretch0_(p.get("stretch0")),
        c_(p.get("damping")) {}

  std::string name() const override { return "spring-pendulum"; }
  std::vector<std::string> component_names() const override { return {"x", "y", "vx", "vy"}; }
  int dim() const override { return 4; }
  State initial_state() const override {
    const double r = L0_ + stretch0_;
    return State{{r * std::sin(theta0_), -r * std::cos(theta0_), 0.0, 0.0}};
  }

  int position_count() const override { return 2; }
  std::optional<PlanePoint> anchor() const override { return PlanePoint{0, 0}; }  // the pivot
  bool forces_depend_on_velocity() const override { return c_ > 0; }
  void acceleration(double, ConstVector q, ConstVector v, Vector a) const override {
    const double r = std::hypot(q[0], q[1]);
    // -k (r - L0) q/r = -k q + k L0 q/r; the bob never sits exactly on the pivot in a
    // meaningful run, and at r = 0 the direction is undefined: take the spring force as 0.
    const double s = r > 0 ? -k_ * (r - L0_) / (r * m_) : 0.0;
    a[0] = s * q[0] - c_ / m_ * v[0];
    a[1] = s * q[1] - g_ - c_ / m_ * v[1];
  }
  void f(double t, const State& s, State& sdot) const override {
    sdot.head<2>() = s.tail<2>();
    acceleration(t, s.head<2>(), s.tail<2>(), sdot.tail<2>());
  }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    const double stretch = std::hypot(s[0], s[1]) - L0_;
    return 0.5 * m_ * (s[2] * s[2] + s[3] * s[3]) + 0.5 * k_ * stretch * stretch + m_ * g_ * s[1];
  }
  // E0 is 0 for e.g. theta0 = pi/2, stretch0 = 0: fall back to the scene's scale m g L0 + k L0^2.
  double energy_scale(const State& s0) const override {
    const double e0 = std::abs(energy(s0)), natural = m_ * g_ * L0_ + k_ * L0_ * L0_;
    return e0 > 1e-8 * natural ? e0 : natural;
  }

  // dF/dq = -k [(1 - L0/r) I + (L0/r) u u^T] with u = q/r; dF/dv = -c I.
  bool has_jacobian() const override { return true; }
  void jacobian(double, const State& s, Eigen::MatrixXd& J) const override {
    const double x = s[0], y = s[1], r = std::hypot(x, y);
    const double ux = x / r, uy = y / r, a = 1 - L0_ / r, b = L0_ / r, km = k_ / m_;
    J.setZero(4, 4);
    J(0, 2) = J(1, 3) = 1;
    J(2, 0) = -km * (a + b * ux * ux);
    J(2, 1) = J(3, 0) = -km * b * ux * uy;
    J(3, 1) = -km * (a + b * uy * uy);
    J(2, 2) = J(3, 3) = -c_ / m_;
  }

  // Linearised about the hanging equilibrium l = L0 + m g/k: stretch mode sqrt(k/m),
  // swing mode sqrt(g/l).
  // The swing a student sees: the small-oscillation period of the pendulum of length
  // l = L0 + m g/k (the stretch mode is faster; a large swing is slower than this).
  std::optional<Period> period() const override {
    if (g_ == 0) return std::nullopt;  // no gravity, no swing
    return Period{2 * std::numbers::pi * std::sqrt((L0_ + m_ * g_ / k_) / g_),
                  "2 pi sqrt(l/g), l = L0 + m g/k: the small-oscillation swing period"};
  }
  double highest_frequency() const override {
    return std::max(std::sqrt(k_ / m_), std::sqrt(g_ / (L0_ + m_ * g_ / k_)));
  }
  std::string time_unit() const override { return "s"; }  // SI: metres, kilograms, seconds
  std::string notes() const override {
    const double l = L0_ + m_ * g_ / k_;
    const double ratio = std::sqrt(k_ / m_) / std::sqrt(g_ / l);
    return "Elastic pendulum: a bob on a spring hanging from the origin (y up). Coordinates x, y\n"
           "in m, velocities in m/s. No closed form: the references give its truth.\n"
           "2:1 resonance: when the stretch frequency sqrt(k/m) is twice the swing frequency\n"
           "sqrt(g/l) (k ~ 4 m g/L0 taking l ~ L0; exactly k = 3 m g/L0 counting the static\n"
           "stretch m g/k in l), energy sloshes back and forth between bouncing and swinging.\n"
           "The default k = 40 sits near it; these settings give omega_stretch/omega_swing = " +
           format_number(std::round(ratio * 1000) / 1000) +
           " at small amplitude\n(the large swing theta0 = 1 rad lowers the swing frequency).";
  }

 private:
  double m_, k_, L0_, g_, theta0_, stretch0_, c_;
};

}  // namespace

ProblemEntry spring_pendulum_problem() {
  return {"spring-pendulum", "elastic pendulum, bob on a spring under gravity (2:1 resonance)",
          [] {
            Parameters p;
            p.real("mass", 1, 0, 1e6, "kg", "bob mass m").min_open = true;
            p.real("stiffness", 40, 0, 1e9, "N/m", "spring stiffness k").min_open = true;
            p.real("rest_length", 1, 0, 1e6, "m", "spring rest length L0").min_open = true;
            p.real("gravity", 9.81, 0, 1e4, "m/s^2", "gravitational acceleration g");
            p.real("theta0", 1.0, -3.14159, 3.14159, "rad", "initial angle from straight down");
            p.real("stretch0", 0.1, -1e6, 1e6, "m", "initial stretch beyond L0 (> -L0)");
            p.real("damping", 0, 0, 1e6, "kg/s", "linear damping c (force -c v)");
            return p;
          },
          [](const Parameters& p) -> std::unique_ptr<Problem> {
            if (!(p.get("rest_length") + p.get("stretch0") > 0))
              throw UsageError("spring-pendulum stretch0=" + format_number(p.get("stretch0")) +
                               " puts the bob on or past the pivot; valid: stretch0 > -rest_length");
            return std::make_unique<SpringPendulum>(p);
          }};
}

}  // namespace solverlab
