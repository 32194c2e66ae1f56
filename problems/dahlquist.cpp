// dahlquist: the test equation y' = lambda y with complex lambda, written as the real
// 2-vector (u, w) for y = u + i w. One step of a one-step solver multiplies y by its
// stability function R(h lambda), which is how stability regions are measured from the
// code itself. Exact solution y0 e^(lambda t).
#include <cmath>
#include <numbers>
#include <complex>

#include "problems/problem.h"

namespace solverlab {
namespace {

class Dahlquist final : public Problem {
 public:
  explicit Dahlquist(const Parameters& p)
      : Problem(p), lambda_(p.get("lambda_re"), p.get("lambda_im")), y0_(p.get("y0")) {}

  std::string name() const override { return "dahlquist"; }
  std::vector<std::string> component_names() const override { return {"re", "im"}; }
  int dim() const override { return 2; }
  State initial_state() const override { return State{{y0_, 0.0}}; }

  void f(double, const State& s, State& sdot) const override {
    sdot[0] = lambda_.real() * s[0] - lambda_.imag() * s[1];
    sdot[1] = lambda_.imag() * s[0] + lambda_.real() * s[1];
  }

  bool has_exact() const override { return true; }
  void exact(double t, State& s) const override {
    const std::complex<double> y = y0_ * std::exp(lambda_ * t);
    s.resize(2);
    s[0] = y.real();
    s[1] = y.imag();
  }

  bool has_jacobian() const override { return true; }
  void jacobian(double, const State&, Eigen::MatrixXd& J) const override {
    J.resize(2, 2);
    J << lambda_.real(), -lambda_.imag(), lambda_.imag(), lambda_.real();
  }

  double highest_frequency() const override { return std::abs(lambda_); }
  std::optional<std::complex<double>> test_eigenvalue() const override {
    if (std::abs(lambda_) == 0) return std::nullopt;  // y' = 0: no ray to compare along
    return lambda_;
  }
  // Periodic only on the imaginary axis (a pure rotation); otherwise y decays or grows.
  std::optional<Period> period() const override {
    if (lambda_.real() != 0 || lambda_.imag() == 0) return std::nullopt;
    return Period{2 * std::numbers::pi / std::abs(lambda_.imag()), "2 pi/|lambda_im| (lambda_re = 0)"};
  }
  std::string notes() const override {
    return "y' = lambda y, complex lambda = lambda_re + i lambda_im, state (Re y, Im y).\n"
           "One step of a one-step solver gives R(h lambda) y: stability regions are measured "
           "on it.";
  }

 private:
  std::complex<double> lambda_;
  double y0_;
};

}  // namespace

ProblemEntry dahlquist_problem() {
  return {"dahlquist", "test equation y' = lambda y, complex lambda (exact solution)",
          [] {
            Parameters p;
            p.real("lambda_re", -1, -1e8, 1e8, "1/time", "real part of lambda");
            p.real("lambda_im", 0, -1e8, 1e8, "1/time", "imaginary part of lambda");
            p.real("y0", 1, -1e6, 1e6, "", "initial value (real)");
            return p;
          },
          [](const Parameters& p) { return std::make_unique<Dahlquist>(p); }};
}

}  // namespace solverlab
