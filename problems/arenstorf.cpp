// arenstorf: the Arenstorf orbit, a periodic orbit of a light body in the restricted three-body
// problem (Earth and Moon on circles, in the frame rotating with them), from Hairer, Norsett &
// Wanner, "Solving Ordinary Differential Equations I", 2nd ed., II.0, eq. (0.1):
//   y1'' = y1 + 2 y2' - mu' (y1 + mu)/D1 - mu (y1 - mu')/D2
//   y2'' = y2 - 2 y1' - mu' y2/D1 - mu y2/D2
//   D1 = ((y1 + mu)^2 + y2^2)^(3/2),  D2 = ((y1 - mu')^2 + y2^2)^(3/2),  mu' = 1 - mu
// with mu = 0.012277471 and, eq. (0.2), y1(0) = 0.994, y1'(0) = 0, y2(0) = 0,
// y2'(0) = -2.00158510637908252240537862224: the orbit is periodic with period
// T = 17.0652165601579625588917206249, so s(T) = s(0), the published state at T.
// State s = [y1, y2, y1', y2'] (mechanical, position_count 2). The Coriolis terms 2 y2' and
// -2 y1' make the forces depend on velocity. Invariant: the Jacobi integral, as an energy
// E = |v|^2/2 - |q|^2/2 - mu'/r1 - mu/r2 (Szebehely, "Theory of Orbits", 1967, 4.2).
// The orbit passes within 0.006 of the Moon at t = 0 (y1 = 0.994, the Moon at 0.9877):
// fixed steps must resolve that pass, which is why HNW use it for step-size control.
#include <cmath>

#include "problems/problem.h"

namespace solverlab {
namespace {

constexpr double mu = 0.012277471;
constexpr double period_T = 17.0652165601579625588917206249;
constexpr double vy0 = -2.00158510637908252240537862224;

class Arenstorf final : public Problem {
 public:
  explicit Arenstorf(const Parameters& p) : Problem(p) {}

  std::string name() const override { return "arenstorf"; }
  std::vector<std::string> component_names() const override { return {"x", "y", "vx", "vy"}; }
  int dim() const override { return 4; }
  State initial_state() const override { return State{{0.994, 0.0, 0.0, vy0}}; }

  int position_count() const override { return 2; }
  bool forces_depend_on_velocity() const override { return true; }  // Coriolis
  void acceleration(double, ConstVector q, ConstVector v, Vector a) const override {
    const double m = 1 - mu;
    const double r1 = std::hypot(q[0] + mu, q[1]), r2 = std::hypot(q[0] - m, q[1]);
    const double d1 = r1 * r1 * r1, d2 = r2 * r2 * r2;
    a[0] = q[0] + 2 * v[1] - m * (q[0] + mu) / d1 - mu * (q[0] - m) / d2;
    a[1] = q[1] - 2 * v[0] - m * q[1] / d1 - mu * q[1] / d2;
  }
  void f(double t, const State& s, State& sdot) const override {
    sdot.head<2>() = s.tail<2>();
    acceleration(t, s.head<2>(), s.tail<2>(), sdot.tail<2>());
  }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    const double m = 1 - mu;
    const double r1 = std::hypot(s[0] + mu, s[1]), r2 = std::hypot(s[0] - m, s[1]);
    return 0.5 * (s[2] * s[2] + s[3] * s[3]) - 0.5 * (s[0] * s[0] + s[1] * s[1]) - m / r1 - mu / r2;
  }

  // da/dq: the centrifugal identity plus each body's tidal tensor -m_k (I/r^3 - 3 d d^T/r^5);
  // da/dv: the Coriolis matrix [[0, 2], [-2, 0]].
  bool has_jacobian() const override { return true; }
  void jacobian(double, const State& s, Eigen::MatrixXd& J) const override {
    const double m = 1 - mu;
    J.setZero(4, 4);
    J(0, 2) = J(1, 3) = 1;
    J(2, 0) = J(3, 1) = 1;
    J(2, 3) = 2;
    J(3, 2) = -2;
    const double centres[2][2] = {{-mu, m}, {m, mu}};  // {position on the x axis, mass}
    for (const auto& [x0, mass] : centres) {
      const double dx = s[0] - x0, dy = s[1], r2 = dx * dx + dy * dy, r = std::sqrt(r2);
      const double c3 = mass / (r2 * r), c5 = 3 * c3 / r2;
      J(2, 0) += -c3 + c5 * dx * dx;
      J(2, 1) += c5 * dx * dy;
      J(3, 0) += c5 * dx * dy;
      J(3, 1) += -c3 + c5 * dy * dy;
    }
  }

  std::optional<Period> period() const override {
    return Period{period_T, "T = 17.0652165601579625588917206249 (HNW I, II.0)"};
  }
  std::vector<PublishedState> published_states() const override {
    return {{period_T, initial_state(),
             "s(T) = s(0): the orbit is periodic (Hairer, Norsett & Wanner I, II.0, eqs. (0.1), (0.2))"}};
  }
  std::string notes() const override {
    return "The Arenstorf orbit of the restricted three-body problem (Earth-Moon, rotating frame;\n"
           "Hairer, Norsett & Wanner I, II.0): periodic with T = 17.0652165601579625588917206249,\n"
           "so the state after one period is the initial state (the published truth at T).\n"
           "Coriolis forces depend on velocity: symplectic and time-reversible properties of the\n"
           "partitioned (Verlet-type) methods do not hold here. The energy is the Jacobi integral.";
  }

};

}  // namespace

ProblemEntry arenstorf_problem() {
  return {"arenstorf", "Arenstorf periodic orbit, restricted three-body problem (HNW I, II.0; s(T) = s(0))",
          [] { return Parameters{}; },
          [](const Parameters& p) { return std::make_unique<Arenstorf>(p); }};
}

}  // namespace solverlab
