#include "experiments/metrics/stability_theory.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "problems/registry.h"
#include "solvers/registry.h"

namespace solverlab {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

double evaluate(const std::vector<double>& c, double s) {
  double sum = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) sum = sum * s + *it;
  return sum;
}

// The positive real roots of c (coefficients from s^0 up, c.back() != 0), ascending.
std::vector<double> positive_roots(const std::vector<double>& c) {
  const int n = int(c.size()) - 1;
  if (n < 1) return {};
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1;
  for (int i = 0; i < n; ++i) companion(i, n - 1) = -c[i] / c[n];
  std::vector<double> roots;
  // Named: a range-for over a temporary solver's eigenvalues() would dangle.
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(companion, false);
  for (const Complex z : solver.eigenvalues()) {
    if (!(z.real() > 0) || std::abs(z.imag()) > 1e-7 * std::max(1.0, z.real())) continue;
    double s = z.real();
    for (int it = 0; it < 4; ++it) {  // Newton: the eigenvalues are not exact
      double f = 0, df = 0;
      for (int i = n; i >= 0; --i) df = df * s + f, f = f * s + c[i];
      if (df == 0) break;
      s -= f / df;
    }
    roots.push_back(s);
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

// |A(s)|^2 for A(s) = sum a_k s^k: the coefficient of s^j is sum_{k+l=j} Re(a_k conj(a_l)),
// and, in `scale`, the sum of |a_k| |a_l| that it cancels from.
void add_modulus_squared(const std::vector<Complex>& a, double sign, std::vector<double>& e,
                         std::vector<double>& scale) {
  for (size_t k = 0; k < a.size(); ++k)
    for (size_t l = 0; l < a.size(); ++l) {
      e[k + l] += sign * (a[k] * std::conj(a[l])).real();
      scale[k + l] += std::abs(a[k]) * std::abs(a[l]);
    }
}

// Stable when every root zeta of rho(zeta) - z sigma(zeta) has |zeta| <= 1 (a linear
// multistep method's root condition). Two steps: the quadratic formula; more: the
// eigenvalues of the companion matrix.
bool root_condition(const Polynomial& rho, const Polynomial& sigma, Complex z) {
  std::vector<Complex> a(std::max(rho.c.size(), sigma.c.size()), 0.0);
  for (size_t i = 0; i < rho.c.size(); ++i) a[i] += rho.c[i];
  for (size_t i = 0; i < sigma.c.size(); ++i) a[i] -= z * sigma.c[i];
  const int n = int(a.size()) - 1;
  double largest = 0;
  if (n == 2) {
    const Complex root = std::sqrt(a[1] * a[1] - 4.0 * a[0] * a[2]), twice = 2.0 * a[2];
    // A real leading coefficient (explicit methods) divides componentwise, exactly.
    const auto over = [&](Complex x) { return twice.imag() == 0 ? x / twice.real() : x / twice; };
    largest = std::max(std::abs(over(-a[1] + root)), std::abs(over(-a[1] - root)));
  } else if (n >= 1) {
    Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(n, n);
    for (int i = 1; i < n; ++i) companion(i, i - 1) = 1;
    for (int i = 0; i < n; ++i) companion(i, n - 1) = -a[i] / a[n];
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> roots(companion, false);
    for (const Complex r : roots.eigenvalues()) largest = std::max(largest, std::abs(r));
  }
  return largest <= 1 + 1e-12;
}

// Where the method first fails the root condition along z = s d; 0 when at once (ab2 on the
// imaginary axis: |zeta| = 1 + y^4/4 + ..., 2.5e-9 past 1 at y = 0.01).
double multistep_extent(const SolverProperties& m, Complex d) {
  return first_failure([&](double s) { return root_condition(m.rho, m.sigma, s * d); });
}

// The first nu > 0 past which |T(nu)| > 2, from the roots of T - 2 and T + 2 (the
// step-matrix trace a partitioned method declares); infinity when there is none.
double oscillator_extent(const Polynomial& trace) {
  std::vector<double> roots;
  for (const double shift : {-2.0, 2.0}) {
    std::vector<double> c = trace.c;
    c[0] += shift;
    while (!c.empty() && c.back() == 0) c.pop_back();
    for (const double r : positive_roots(c)) roots.push_back(r);
  }
  std::sort(roots.begin(), roots.end());
  for (const double nu : roots)
    if (std::abs(trace(nu * (1 + 1e-6)).real()) > 2) return nu;
  return infinity;
}

}  // namespace

double first_failure(const std::function<bool(double s)>& stable) {
  for (int j = 1; j <= 800; ++j) {
    if (stable(0.01 * j)) continue;
    if (j == 1) return 0;
    double lo = 0.01 * (j - 1), hi = 0.01 * j;
    while (hi - lo > 1e-12) (stable(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    return lo;
  }
  return infinity;
}

double ray_extent(const RationalFunction& r, Complex d) {
  const auto along = [&](const Polynomial& p) {
    std::vector<Complex> a(p.c.size());
    Complex power = 1;
    for (size_t k = 0; k < p.c.size(); ++k) a[k] = p.c[k] * power, power *= d;
    return a;
  };
  const size_t n = 2 * std::max(r.p.c.size(), r.q.c.size()) - 1;
  std::vector<double> e(n, 0.0), scale(n, 0.0);
  add_modulus_squared(along(r.p), +1, e, scale);
  add_modulus_squared(along(r.q), -1, e, scale);
  // A coefficient that cancels to round-off is zero (e.g. y^2 in rk4's |R(iy)|^2 - 1).
  for (size_t j = 0; j < n; ++j)
    if (std::abs(e[j]) <= 1e-12 * scale[j]) e[j] = 0;
  while (!e.empty() && e.back() == 0) e.pop_back();
  const auto lowest = std::find_if(e.begin(), e.end(), [](double x) { return x != 0; });
  if (lowest == e.end()) return infinity;  // |R| = 1 on the whole ray
  const std::vector<double> f(lowest, e.end());  // E / s^m
  if (f[0] > 0) return 0;
  for (const double s : positive_roots(f))
    if (evaluate(f, s * (1 + 1e-6)) > 0) return s;
  return infinity;
}

std::optional<TheoryLimit> theory_limit(const std::string& solver, const std::string& problem,
                                        const std::vector<std::string>& settings) {
  // A linear test scene (Problem::test_eigenvalue) is stable where y' = lambda y is, along
  // lambda's ray; other scenes have no closed-form limit.
  const auto scene = make_problem(problem, settings);
  const auto lambda = scene->test_eigenvalue();
  if (!lambda) return std::nullopt;
  const Complex direction = *lambda / std::abs(*lambda);
  const SolverProperties& declared = make_solver(solver)->properties();
  // A mechanical oscillator (x'' = -omega^2 x, lambda = i omega): a symplectic method's limit
  // is that of its step matrix, whose trace it declares.
  const bool oscillator = scene->position_count() > 0 && lambda->real() == 0;
  if (oscillator && declared.symplectic && !declared.oscillator_trace.empty())
    return TheoryLimit{oscillator_extent(declared.oscillator_trace), "step matrix"};
  if (!declared.rho.empty()) return TheoryLimit{multistep_extent(declared, direction), "rho - z sigma"};
  if (const auto r = known_stability_function(solver)) return TheoryLimit{ray_extent(*r, direction), "R(z)"};
  return std::nullopt;
}

}  // namespace solverlab
