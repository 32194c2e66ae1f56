// planar-pendulum: theta'' = -(g/L) sin theta, a nonlinear oscillator whose period grows with
// its amplitude. State s = [theta; omega]. Energy per unit mass E = L^2 omega^2/2 +
// g L (1 - cos theta) is conserved. Period from rest at amplitude a: 4 sqrt(L/g) K(sin(a/2))
// (K the complete elliptic integral of the first kind; Landau & Lifshitz, Mechanics, 11).
#include <cmath>

#include "problems/problem.h"

namespace solverlab {
namespace {

class PlanarPendulum final : public Problem {
 public:
  explicit PlanarPendulum(const Parameters& p)
      : Problem(p), L_(p.get("length")), g_(p.get("gravity")), theta0_(p.get("theta0")), omega0_(p.get("omega0")) {}

  std::string name() const override { return "planar-pendulum"; }
  std::vector<std::string> component_names() const override { return {"theta", "omega"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{theta0_, omega0_}}; }
  void f(double, const State& s, State& sdot) const override {
    sdot[0] = s[1];
    sdot[1] = -g_ / L_ * std::sin(s[0]);
  }
  int position_count() const override { return 1; }  // mechanical: Verlet-type solvers run it
  void acceleration(double, ConstVector q, ConstVector, Vector a) const override { a[0] = -g_ / L_ * std::sin(q[0]); }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override { return L_ * L_ * s[1] * s[1] / 2 + g_ * L_ * (1 - std::cos(s[0])); }

  bool has_jacobian() const override { return true; }
  void jacobian(double, const State& s, Eigen::MatrixXd& J) const override {
    J.resize(2, 2);
    J << 0, 1, -g_ / L_ * std::cos(s[0]), 0;
  }

  double highest_frequency() const override { return std::sqrt(g_ / L_); }
  // The swing's amplitude a from the energy (1 - cos a = E/(g L)); none when it goes over the top.
  std::optional<Period> period() const override {
    const double c = 1 - energy(initial_state()) / (g_ * L_);
    if (!(c > -1)) return std::nullopt;
    return Period{4 * std::sqrt(L_ / g_) * std::comp_ellint_1(std::sin(std::acos(c) / 2)),
                  "4 sqrt(L/g) K(sin(a/2)), a the amplitude"};
  }
  std::string time_unit() const override { return "s"; }
  // What `describe` says about it (every registered scene has notes: tests/problems_test.cpp).
  std::string notes() const override {
    return "A planar pendulum from rest at theta0 (1 rad): small swings have period 2 pi sqrt(L/g),\n"
           "wider ones a longer period, 4 sqrt(L/g) K(sin(a/2)). Energy per unit mass is conserved.";
  }

 private:
  double L_, g_, theta0_, omega0_;
};

}  // namespace

ProblemEntry planar_pendulum_problem() {
  return {"planar-pendulum", "pendulum theta'' = -(g/L) sin theta (period grows with amplitude)",
          [] {
            Parameters p;
            p.real("length", 1, 0, 1e6, "m", "length L").min_open = true;
            p.real("gravity", 9.81, 0, 1e4, "m/s^2", "gravitational acceleration g").min_open = true;
            p.real("theta0", 1, -3.14159, 3.14159, "rad", "initial angle from straight down");
            p.real("omega0", 0, -1e6, 1e6, "rad/s", "initial angular velocity");
            return p;
          },
          [](const Parameters& p) { return std::make_unique<PlanarPendulum>(p); }};
}

}  // namespace solverlab
