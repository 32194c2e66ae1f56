// harmonic: the undamped oscillator x'' = -omega^2 x, the calibration scene whose exact
// solution x(t) = x0 cos(wt) + (v0/w) sin(wt) every solver's order is checked against.
// State s = [x; v]. Energy E = v^2/2 + w^2 x^2/2 (per unit mass) is exactly conserved.
#include <cmath>
#include <numbers>

#include "problems/problem.h"

namespace solverlab {
namespace {

class Harmonic final : public Problem {
 public:
  explicit Harmonic(const Parameters& p)
      : Problem(p), omega_(p.get("omega")), x0_(p.get("x0")), v0_(p.get("v0")) {}

  std::string name() const override { return "harmonic"; }
  std::vector<std::string> component_names() const override { return {"x", "v"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{x0_, v0_}}; }

  void f(double, const State& s, State& sdot) const override {
    sdot[0] = s[1];
    sdot[1] = -omega_ * omega_ * s[0];
  }
  int position_count() const override { return 1; }
  void acceleration(double, ConstVector q, ConstVector, Vector a) const override {
    a[0] = -omega_ * omega_ * q[0];
  }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    return 0.5 * s[1] * s[1] + 0.5 * omega_ * omega_ * s[0] * s[0];
  }

  bool has_exact() const override { return true; }
  void exact(double t, State& s) const override {
    const double c = std::cos(omega_ * t), sn = std::sin(omega_ * t);
    s.resize(2);
    s[0] = x0_ * c + v0_ / omega_ * sn;
    s[1] = -x0_ * omega_ * sn + v0_ * c;
  }

  bool has_jacobian() const override { return true; }
  void jacobian(double, const State&, Eigen::MatrixXd& J) const override {
    J.resize(2, 2);
    J << 0, 1, -omega_ * omega_, 0;
  }

  double highest_frequency() const override { return omega_; }
  std::optional<Period> period() const override { return Period{2 * std::numbers::pi / omega_, "2 pi/omega"}; }
  std::optional<std::complex<double>> test_eigenvalue() const override { return std::complex<double>(0, omega_); }
  std::string notes() const override {
    return "x'' = -omega^2 x; exact solution x0 cos(wt) + (v0/w) sin(wt); period 2 pi/omega.\n"
           "Stability limits are read as omega*dt (velocity-verlet: 2, rk4: 2 sqrt 2).";
  }

 private:
  double omega_, x0_, v0_;
};

}  // namespace

ProblemEntry harmonic_problem() {
  return {"harmonic", "undamped oscillator x'' = -omega^2 x (exact solution)",
          [] {
            Parameters p;
            p.real("omega", 1, 0, 1e6, "rad/time", "angular frequency").min_open = true;
            p.real("x0", 1, -1e6, 1e6, "length", "initial position");
            p.real("v0", 0, -1e6, 1e6, "length/time", "initial velocity");
            return p;
          },
          [](const Parameters& p) { return std::make_unique<Harmonic>(p); }};
}

}  // namespace solverlab
