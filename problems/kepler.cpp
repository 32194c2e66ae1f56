// kepler: the orbiting moon, a point mass around a fixed centre of attraction.
//   q'' = -mu q / (|q|^2 + eps^2)^(3/2)           (eps: the course's r0 softening)
// State s = [x, y, vx, vy] (s = [q; v], position_count 2). Units: semi-major axis 1
// (length unit), mu in length^3/time^2, so the period is 2 pi / sqrt(mu).
// Start at pericentre: q = (1 - e, 0), v = (0, sqrt(mu (1 + e)/(1 - e))) (vis-viva, a = 1).
// Invariants: energy E = |v|^2/2 - mu/sqrt(|q|^2 + eps^2) (= -mu/2 when eps = 0) and the
// angular momentum L = x vy - y vx (= sqrt(mu (1 - e^2)) when eps = 0): the force is central.
// Exact solution (eps = 0) from Kepler's equation M = E - e sin E, M = sqrt(mu) t, solved by
// Newton's method on the eccentric anomaly E; then x = cos E - e, y = sqrt(1-e^2) sin E
// (Murray & Dermott, "Solar System Dynamics", 2.4-2.5; Danby, "Fundamentals of Celestial
// Mechanics", 6.6 for the starting guesses).
#include <cmath>
#include <numbers>

#include "problems/problem.h"

namespace solverlab {
namespace {

class Kepler final : public Problem {
 public:
  explicit Kepler(const Parameters& p)
      : Problem(p), mu_(p.get("mu")), e_(p.get("eccentricity")), eps_(p.get("softening")) {}

  std::string name() const override { return "kepler"; }
  std::vector<std::string> component_names() const override { return {"x", "y", "vx", "vy"}; }
  int dim() const override { return 4; }
  State initial_state() const override {
    return State{{1 - e_, 0.0, 0.0, std::sqrt(mu_ * (1 + e_) / (1 - e_))}};
  }

  int position_count() const override { return 2; }
  void acceleration(double, ConstVector q, ConstVector, Vector a) const override {
    const double d = q[0] * q[0] + q[1] * q[1] + eps_ * eps_;
    const double c = -mu_ / (d * std::sqrt(d));
    a[0] = c * q[0];
    a[1] = c * q[1];
  }
  void f(double t, const State& s, State& sdot) const override {
    sdot.head<2>() = s.tail<2>();
    acceleration(t, s.head<2>(), s.tail<2>(), sdot.tail<2>());
  }

  bool has_energy() const override { return true; }
  double energy(const State& s) const override {
    const double d = s[0] * s[0] + s[1] * s[1] + eps_ * eps_;
    return 0.5 * (s[2] * s[2] + s[3] * s[3]) - mu_ / std::sqrt(d);
  }
  std::vector<std::string> invariant_names() const override { return {"angular_momentum"}; }
  double invariant(int index, const State& s) const override {
    if (index != 0) return Problem::invariant(index, s);
    return s[0] * s[3] - s[1] * s[2];
  }

  bool has_exact() const override { return eps_ == 0; }
  void exact(double t, State& s) const override {
    const double n = std::sqrt(mu_);  // mean motion for a = 1
    const double E = eccentric_anomaly(n * t);
    const double c = std::cos(E), sn = std::sin(E), b = std::sqrt(1 - e_ * e_);
    const double Edot = n / (1 - e_ * c);
    s.resize(4);
    s << c - e_, b * sn, -sn * Edot, b * c * Edot;
  }

  // d a / d q = -mu [I/d^(3/2) - 3 q q^T / d^(5/2)], d = |q|^2 + eps^2; a is independent of v.
  bool has_jacobian() const override { return true; }
  void jacobian(double, const State& s, Eigen::MatrixXd& J) const override {
    const double x = s[0], y = s[1], d = x * x + y * y + eps_ * eps_;
    const double c3 = mu_ / (d * std::sqrt(d)), c5 = 3 * c3 / d;
    J.setZero(4, 4);
    J(0, 2) = J(1, 3) = 1;
    J(2, 0) = -c3 + c5 * x * x;
    J(2, 1) = J(3, 0) = c5 * x * y;
    J(3, 1) = -c3 + c5 * y * y;
  }

  // The largest |eigenvalue| of the Jacobian occurs at pericentre r_p = 1 - e: the tidal
  // tensor has eigenvalues -mu/d^(3/2) (transverse) and mu (2 r^2 - eps^2)/d^(5/2) (radial).
  // Kepler's third law with semi-major axis 1; with softening the orbit precesses and
  // no longer closes, so it has no period.
  std::optional<Period> period() const override {
    if (eps_ != 0) return std::nullopt;
    return Period{2 * std::numbers::pi / std::sqrt(mu_), "2 pi/sqrt(mu), the orbital period"};
  }
  double highest_frequency() const override {
    const double r = 1 - e_, d = r * r + eps_ * eps_;
    const double transverse = mu_ / (d * std::sqrt(d));
    const double radial = std::abs(mu_ * (2 * r * r - eps_ * eps_)) / (d * d * std::sqrt(d));
    return std::sqrt(std::max(transverse, radial));
  }
  std::string notes() const override {
    return "A moon on a Kepler ellipse with semi-major axis 1, starting at pericentre (1-e, 0);\n"
           "period 2 pi/sqrt(mu). Invariants: energy (-mu/2) and angular momentum\n"
           "(sqrt(mu (1-e^2))). Exact solution from Kepler's equation when softening = 0.\n"
           "At e = 0.99 the pericentre passage is 100x closer than the apocentre and ~2000x\n"
           "faster in angle: fixed steps must resolve it; the softening r0 removes the 1/r^2\n"
           "singularity (the course's divide-by-zero guard) but changes the orbit (it precesses).";
  }

 private:
  // Solves E - e sin E = M to round-off. M is reduced to [0, pi] by symmetry; there
  // g(E) = E - e sin E - M is increasing and convex, so Newton from the right of the root
  // (E0 = pi) converges monotonically for every e < 1; for small e the guess M + e sin M
  // is already close (Danby 6.6). The iteration stops when the correction no longer shrinks.
  double eccentric_anomaly(double mean_anomaly) const {
    constexpr double two_pi = 2 * std::numbers::pi;
    double M = mean_anomaly - two_pi * std::floor(mean_anomaly / two_pi);  // [0, 2 pi)
    const bool mirrored = M > std::numbers::pi;
    if (mirrored) M = two_pi - M;
    double E = e_ < 0.8 ? M + e_ * std::sin(M) : std::numbers::pi;
    double last = INFINITY;
    for (int i = 0; i < 100; ++i) {
      const double dE = (E - e_ * std::sin(E) - M) / (1 - e_ * std::cos(E));
      E -= dE;
      if (std::abs(dE) <= 1e-15 * std::max(1.0, E) || std::abs(dE) >= last) break;
      last = std::abs(dE);
    }
    return mirrored ? two_pi - E : E;
  }

  double mu_, e_, eps_;
};

}  // namespace

ProblemEntry kepler_problem() {
  return {"kepler", "orbiting moon q'' = -mu q/(|q|^2+eps^2)^(3/2) (exact solution when eps=0)",
          [] {
            Parameters p;
            p.real("mu", 1, 0, 1e6, "length^3/time^2", "gravitational parameter G M")
                .min_open = true;
            p.real("eccentricity", 0.6, 0, 1, "", "orbit eccentricity e, 0 <= e < 1")
                .max_open = true;
            p.real("softening", 0, 0, 1e3, "length", "softening radius eps (the course's r0)");
            return p;
          },
          [](const Parameters& p) { return std::make_unique<Kepler>(p); }};
}

}  // namespace solverlab
