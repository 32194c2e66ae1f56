#include "experiments/metrics/stability_functions.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/format.h"

namespace solverlab {

std::optional<RationalFunction> known_stability_function(const std::string& spec) {
  const auto solver = make_solver(spec);
  const auto& r = solver->properties().stability_function;
  if (!r) return std::nullopt;
  return r(solver->options());
}

std::vector<Complex> unit_modulus_curve(const RationalFunction& r, int thetas, const Box& box) {
  std::vector<Complex> points;
  const size_t n = std::max(r.p.c.size(), r.q.c.size());
  for (int k = 0; k < thetas; ++k) {
    const Complex w = std::polar(1.0, 2 * std::numbers::pi * k / thetas);
    std::vector<Complex> a(n, 0.0);  // P - w Q
    for (size_t i = 0; i < r.p.c.size(); ++i) a[i] += r.p.c[i];
    for (size_t i = 0; i < r.q.c.size(); ++i) a[i] -= w * r.q.c[i];
    double largest = 0;
    for (const Complex& x : a) largest = std::max(largest, std::abs(x));
    // A vanishing leading coefficient is a root at infinity (e.g. implicit midpoint at w = -1).
    while (a.size() > 1 && std::abs(a.back()) <= 1e-13 * largest) a.pop_back();
    const int degree = int(a.size()) - 1;
    if (degree < 1) continue;
    Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
    for (int i = 1; i < degree; ++i) companion(i, i - 1) = 1;
    for (int i = 0; i < degree; ++i) companion(i, degree - 1) = -a[i] / a[degree];
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> roots(companion, false);
    for (Complex z : roots.eigenvalues()) {
      for (int it = 0; it < 3; ++it) {  // Newton on P - w Q: the eigenvalues are not exact
        Complex f = 0, df = 0;
        for (int i = degree; i >= 0; --i) df = df * z + f, f = f * z + a[i];
        if (std::abs(df) == 0) break;
        z -= f / df;
      }
      if (std::isfinite(z.real()) && std::isfinite(z.imag()) && box.contains(z)) points.push_back(z);
    }
  }
  return points;
}

std::optional<Complex> one_step_factor(const std::string& spec, Complex z) {
  auto problem = make_problem("dahlquist", {"lambda_re=" + format_number(z.real()),
                                            "lambda_im=" + format_number(z.imag()), "y0=1"});
  auto solver = make_solver(spec);
  System sys(*problem);
  State s1 = problem->initial_state(), s2 = s1;
  solver->reset(sys, 0, s1, 1.0);
  if (!solver->step(sys, 0, s1, 1.0, s2).ok) return std::nullopt;
  const Complex r(s2[0], s2[1]);
  if (!std::isfinite(r.real()) || !std::isfinite(r.imag())) return std::nullopt;
  return r;
}

const CsvRow& stability_map_header() {
  static const CsvRow header = {"re", "im", "abs_R", "log10_abs_R_clipped", "stable", "analytic_stable"};
  return header;
}

std::vector<CsvRow> stability_map_rows(const std::string& spec, double spacing) {
  constexpr double clip = 2;  // log10 |R| shown in [-2, 2]
  const Box& box = stability_map_box;
  const int nx = int(std::lround((box.re_max - box.re_min) / spacing)) + 1;
  const int ny = int(std::lround((box.im_max - box.im_min) / spacing)) + 1;
  const auto formula = known_stability_function(spec);
  std::vector<CsvRow> rows;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Complex z(box.re_min + (box.re_max - box.re_min) * i / (nx - 1),
                      box.im_min + (box.im_max - box.im_min) * j / (ny - 1));
      const auto r = one_step_factor(spec, z);
      const double a = r ? std::abs(*r) : INFINITY;
      const double shown = std::isfinite(a) ? std::clamp(std::log10(a), -clip, clip) : clip;
      rows.push_back({csv_number(z.real()), csv_number(z.imag()), csv_number(a), csv_number(shown),
                      a <= 1 + 1e-12 ? "1" : "0",
                      formula ? (std::abs((*formula)(z)) <= 1 + 1e-12 ? "1" : "0") : missing_value});
    }
  }
  return rows;
}

std::vector<CsvRow> declared_boundary_rows(const std::string& solver, const std::string& spec) {
  std::vector<CsvRow> rows;
  if (const auto r = known_stability_function(spec))
    for (Complex z : unit_modulus_curve(*r, 720, stability_map_box))
      rows.push_back({solver, csv_number(z.real()), csv_number(z.imag())});
  return rows;
}

std::vector<std::string> one_step_solvers() {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) {
    auto s = make_solver(e.name);
    if (s->is_one_step() && !s->properties().needs_mechanical && !s->is_adaptive()) names.push_back(e.name);
  }
  return names;
}

double stability_extent(const std::string& spec, Complex direction, double r_max, double resolution) {
  const auto stable = [&](double s, double tolerance) {
    const auto r = one_step_factor(spec, s * direction);
    return r && std::abs(*r) <= 1 + tolerance;
  };
  // The first point is held to a few ulps: |R| - 1 may start as a high power of s
  // (backwind-midpoint k = 1: |R(iy)|^2 = 1 + y^6/8 + ..., 6e-14 at y = 0.01), which
  // 1e-12 would pass as an interval (0.0159); further out 1e-12 absorbs the
  // solvers' own tolerances where |R| = 1 exactly (implicit midpoint on the imaginary axis).
  const int points = int(std::ceil(r_max / resolution));
  for (int j = 1; j <= points; ++j) {
    const double s = std::min(j * resolution, r_max);
    if (stable(s, j == 1 ? 1e-15 : 1e-12)) continue;
    if (j == 1) return 0;
    double lo = (j - 1) * resolution, hi = s;
    while (hi - lo > 1e-6) (stable(0.5 * (lo + hi), 1e-12) ? lo : hi) = 0.5 * (lo + hi);
    return lo;
  }
  return r_max;
}

}  // namespace solverlab
