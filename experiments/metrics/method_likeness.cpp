// What a solver's measured steps are like (solverlab check's "behaves like" lines):
// method_likeness.h says what each function measures.
#include "experiments/metrics/method_likeness.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "experiments/metrics/stability_functions.h"
#include "experiments/metrics/step_map.h"
#include "solvers/registry.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

namespace {

std::string term(double c, int k, bool first) {
  const double a = std::abs(c);
  std::string sign = c < 0 ? (first ? "-" : " - ") : (first ? "" : " + ");
  const std::string power = k == 0 ? "" : k == 1 ? "z" : "z^" + std::to_string(k);
  if (k == 0) return sign + format_significant(a, 6);
  if (std::abs(a - 1) <= 1e-12) return sign + power;
  const double inverse = 1 / a;
  if (std::abs(inverse - std::round(inverse)) <= 1e-9 * inverse && inverse < 1e7)
    return sign + power + "/" + std::to_string(long(std::round(inverse)));
  return sign + format_significant(a, 6) + " " + power;
}

}  // namespace

std::string polynomial_text(const Polynomial& p) {
  std::string text;
  for (size_t k = 0; k < p.c.size(); ++k)
    if (std::abs(p.c[k]) > 1e-14) text += term(p.c[k], int(k), text.empty());
  return text.empty() ? "0" : text;
}

std::vector<Complex> comparison_points() {
  std::vector<Complex> zs = {{-0.5, 0}, {0.3, 0.8}, {-1.2, 0.4}, {0, 2}, {-2.5, 0}, {-0.1, -1.7}, {-4, 3}, {0.5, -0.2}};
  for (int j = 0; j < 16; ++j) zs.push_back(std::polar(0.5, 2 * std::numbers::pi * (j + 0.5) / 16));
  return zs;
}

double relative_miss(Complex measured, Complex expected) {
  return std::abs(measured - expected) / std::max(1.0, std::abs(expected));
}

std::vector<std::string> same_stability_function(const std::string& self, const std::vector<Complex>& zs,
                                                 const std::vector<std::optional<Complex>>& measured,
                                                 std::string& formula) {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) {
    if (e.name == self || !e.properties.stability_function) continue;
    const RationalFunction r = e.properties.stability_function(e.options());
    bool same = true;
    for (size_t i = 0; i < zs.size() && same; ++i) same = measured[i] && relative_miss(*measured[i], r(zs[i])) <= identity_rounding;
    if (!same) continue;
    if (names.empty()) formula = stability_function_text(r);
    names.push_back(e.name);
  }
  return names;
}

std::vector<std::string> same_step_matrix(const std::string& self, const Eigen::Matrix2d& m3, const Eigen::Matrix2d& m7) {
  std::vector<std::string> names;
  for (const auto& e : solver_registry()) {
    if (e.name == self || e.properties.steps != 1) continue;
    if (make_solver(e.name)->is_adaptive()) continue;
    const auto o3 = step_matrix(e.name, 0.3), o7 = step_matrix(e.name, 0.7);
    if (o3 && o7 && (*o3 - m3).cwiseAbs().maxCoeff() <= identity_rounding && (*o7 - m7).cwiseAbs().maxCoeff() <= identity_rounding)
      names.push_back(e.name);
  }
  return names;
}

std::string possessive_names(std::vector<std::string> names) {
  for (auto& n : names) n += "'s";
  return join_words(names);
}

std::optional<double> linear_order_from_step_matrix(const std::string& spec) {
  const auto miss = [&](double h) -> std::optional<double> {
    const auto m = step_matrix(spec, h);
    if (!m) return std::nullopt;
    Eigen::Matrix2d exact;
    exact << std::cos(h), std::sin(h), -std::sin(h), std::cos(h);
    return (*m - exact).cwiseAbs().maxCoeff();
  };
  const auto a = miss(0.1), b = miss(0.05);
  if (!a || !b || !(*b > 0)) return std::nullopt;
  return std::log2(*a / *b) - 1;
}

std::optional<std::vector<double>> measured_taylor_coefficients(const std::string& spec, int degree) {
  constexpr int points = 32;
  constexpr double radius = 0.5;
  std::vector<Complex> values;
  for (int j = 0; j < points; ++j) {
    const auto r = one_step_factor(spec, std::polar(radius, 2 * std::numbers::pi * j / points));
    if (!r) return std::nullopt;
    values.push_back(*r);
  }
  std::vector<double> c;
  for (int k = 0; k <= degree; ++k) {
    Complex sum = 0;
    for (int j = 0; j < points; ++j) sum += values[j] * std::polar(1.0, -2 * std::numbers::pi * j * k / points);
    const double ck = sum.real() / points / std::pow(radius, k);
    c.push_back(std::abs(ck) < 1e-14 / std::pow(radius, k) ? 0.0 : ck);  // below rounding
  }
  return c;
}

std::string stability_function_text(const RationalFunction& r) {
  const std::string p = polynomial_text(r.p);
  if (r.q.c.size() <= 1 && (r.q.c.empty() || r.q.c[0] == 1)) return p;
  const auto wrapped = [](const Polynomial& x, const std::string& t) {
    return std::count_if(x.c.begin(), x.c.end(), [](double c) { return std::abs(c) > 1e-14; }) > 1 ? "(" + t + ")" : t;
  };
  return wrapped(r.p, p) + "/" + wrapped(r.q, polynomial_text(r.q));
}

}  // namespace solverlab
