// What a solver's measured steps are like, for `solverlab check` (solver_check.h): its R(z)
// in the project's words, R's Taylor coefficients measured from the code, and the registered
// methods whose declared R(z) or step matrix on harmonic it reproduces to rounding.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "solvers/stability_function.h"

namespace solverlab {

// "To rounding": the tolerance of an identity (two methods' R or step matrices the same).
inline constexpr double identity_rounding = 1e-12;

// "1 + z + z^2/2", "1/(1 - z)": R(z) in the project's words.
std::string polynomial_text(const Polynomial& p);
std::string stability_function_text(const RationalFunction& r);

// R(z)'s Taylor coefficients from the code: steps on dahlquist at 32 points of |z| = 1/2,
// by the discrete Cauchy integral c_k = mean_j R(z_j) z_j^(-k) (aliasing from c_(k+32)
// 2^-32, rounding 1e-16 2^k); `degree` + 1 of them. nullopt when a step fails.
std::optional<std::vector<double>> measured_taylor_coefficients(const std::string& spec, int degree = 8);

// Points where R is compared: the tests' 8 (to |z| = 5) and 16 on |z| = 1/2.
std::vector<Complex> comparison_points();
// |measured - expected| relative to max(1, |expected|).
double relative_miss(Complex measured, Complex expected);

// The registered one-step methods other than `self` whose declared R(z) equals the measured
// steps at `zs` to rounding; `formula` gets the first one's R(z) in words.
std::vector<std::string> same_stability_function(const std::string& self, const std::vector<Complex>& zs,
                                                 const std::vector<std::optional<Complex>>& measured,
                                                 std::string& formula);
// The registered one-step fixed-step methods other than `self` whose step matrix on harmonic
// at h = 0.3 and 0.7 equals m3 and m7 to rounding.
std::vector<std::string> same_step_matrix(const std::string& self, const Eigen::Matrix2d& m3, const Eigen::Matrix2d& m7);
// "midpoint's and heun's".
std::string possessive_names(std::vector<std::string> names);

// The local order of the step matrix against the exact rotation exp(hA), A = [0 1; -1 0]:
// |M(h) - exp(hA)| ~ C h^(p+1) for a method of order p on linear problems.
std::optional<double> linear_order_from_step_matrix(const std::string& spec);

}  // namespace solverlab
