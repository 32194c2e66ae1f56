// forced-oscillator: the undamped oscillator driven by an external periodic force,
//   x'' + omega^2 x = A cos(Omega t)
// the one scene whose f depends on t: a solver that evaluates a stage at the wrong time
// loses its order here (on every autonomous scene such a bug is invisible).
// State s = [x; v] (position_count 1). Parameters omega (natural frequency), amplitude A,
// forcing_omega Omega, x0, v0. Energy E = v^2/2 + omega^2 x^2/2 (per unit mass) is NOT
// conserved: the force does work, dE/dt = A cos(Omega t) v.
// Exact solution (Omega != omega), with B = A/(omega^2 - Omega^2) the forced response:
//   x(t) = (x0 - B) cos(omega t) + (v0/omega) sin(omega t) + B cos(Omega t)
//   v(t) = -(x0 - B) omega sin(omega t) + v0 cos(omega t) - B Omega sin(Omega t)
// Near resonance the two cosines of amplitude |B| ~ |A|/(2 omega |Omega - omega|) cancel,
// losing ~log10(omega/|Omega - omega|) digits: |Omega - omega| <= 1e-6 omega is refused,
// which keeps the exact solution (every run's truth) well inside the 1e-9 a truth must meet.
// Source: Kreyszig, "Advanced Engineering Mathematics", 2.8 (forced oscillations, beats,
// resonance); Boyce & DiPrima, "Elementary Differential Equations", forced vibrations.
#include <cmath>

#include "problems/problem.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {
namespace {

constexpr double resonance_gap = 1e-6;  // smallest |Omega - omega| / omega accepted

class ForcedOscillator final : public Problem {
 public:
  explicit ForcedOscillator(const Parameters& p)
      : Problem(p),
        omega_(p.get("omega")),
        A_(p.get("amplitude")),
        Omega_(p.get("forcing_omega")),
        x0_(p.get("x0")),
        v0_(p.get("v0")),
        B_(A_ / (omega_ * omega_ - Omega_ * Omega_)) {}

  std::string name() const override { return "forced-oscillator"; }
  std::vector<std::string> component_names() const override { return {"x", "v"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{x0_, v0_}}; }

  void f(double t, const State& s, State& sdot) const override {
    sdot[0] = s[1];
    sdot[1] = -omega_ * omega_ * s[0] + A_ * std::cos(Omega_ * t);
  }
  int position_count() const override { return 1; }
  void acceleration(double t, ConstVector q, ConstVector, Vector a) const override {
    a[0] = -omega_ * omega_ * q[0] + A_ * std::cos(Omega_ * t);
  }
  bool forces_depend_on_time() const override { return A_ != 0; }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    return 0.5 * s[1] * s[1] + 0.5 * omega_ * omega_ * s[0] * s[0];
  }
  // |E0| is no scale for an energy the forcing changes by O(1) (and E0 = 0 from rest at
  // x0 = 0): take the bound of E along the exact solution, |x| <= c + |B| and
  // |v| <= omega c + Omega |B| with c the free oscillation's amplitude, so the exact
  // solution never exceeds a relative energy change of 1 (the stability criterion).
  double energy_scale(const State&) const override {
    const double c = std::hypot(x0_ - B_, v0_ / omega_), b = std::abs(B_);
    const double v_max = omega_ * c + Omega_ * b, x_max = c + b;
    const double bound = 0.5 * v_max * v_max + 0.5 * omega_ * omega_ * x_max * x_max;
    return bound > 0 ? bound : 1.0;  // x0 = v0 = A = 0: the oscillator stays at rest
  }

  bool has_exact() const override { return true; }
  void exact(double t, State& s) const override {
    const double c = std::cos(omega_ * t), sn = std::sin(omega_ * t);
    s.resize(2);
    s[0] = (x0_ - B_) * c + v0_ / omega_ * sn + B_ * std::cos(Omega_ * t);
    s[1] = -(x0_ - B_) * omega_ * sn + v0_ * c - B_ * Omega_ * std::sin(Omega_ * t);
  }

  bool has_jacobian() const override { return true; }
  void jacobian(double, const State&, Eigen::MatrixXd& J) const override {
    J.resize(2, 2);
    J << 0, 1, -omega_ * omega_, 0;  // the forcing depends on t only
  }

  // The forcing adds no eigenvalue: stability limits are those of harmonic, read as omega dt.
  double highest_frequency() const override { return omega_; }
  std::string notes() const override {
    return "x'' + omega^2 x = A cos(Omega t): an undamped oscillator driven at Omega != omega;\n"
           "f depends on t, so a solver that evaluates a stage at the wrong time loses its\n"
           "order here. Exact solution (x0 - B) cos(wt) + (v0/w) sin(wt) + B cos(Omega t),\n"
           "B = A/(omega^2 - Omega^2): beats of period 2 pi/|Omega - omega| near resonance.\n"
           "The energy v^2/2 + omega^2 x^2/2 is NOT conserved: the forcing does work,\n"
           "dE/dt = A cos(Omega t) v. Relative energy errors are taken against the bound of E\n"
           "along the exact solution, not against E0.";
  }

 private:
  double omega_, A_, Omega_, x0_, v0_, B_;
};

}  // namespace

ProblemEntry forced_oscillator_problem() {
  return {"forced-oscillator",
          "driven oscillator x'' + omega^2 x = A cos(Omega t), time-dependent (exact solution)",
          [] {
            Parameters p;
            p.real("omega", 1, 0, 1e6, "rad/time", "natural angular frequency").min_open = true;
            p.real("amplitude", 0.5, -1e6, 1e6, "length/time^2", "forcing amplitude A");
            p.real("forcing_omega", 1.7, 0, 1e6, "rad/time", "forcing angular frequency Omega");
            p.real("x0", 1, -1e6, 1e6, "length", "initial position");
            p.real("v0", 0, -1e6, 1e6, "length/time", "initial velocity");
            return p;
          },
          [](const Parameters& p) -> std::unique_ptr<Problem> {
            const double w = p.get("omega"), W = p.get("forcing_omega");
            if (!(std::abs(W - w) > resonance_gap * w))
              throw UsageError("forced-oscillator forcing_omega=" + format_number(W) +
                               " is at resonance with omega=" + format_number(w) +
                               " (the response grows without bound); valid: "
                               "|forcing_omega - omega| > " + format_number(resonance_gap) +
                               " omega");
            return std::make_unique<ForcedOscillator>(p);
          }};
}

}  // namespace solverlab
