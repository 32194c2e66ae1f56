// Polynomials and rational functions in z = h lambda, in which a solver declares its
// stability function R(z) = P(z)/Q(z) (SolverProperties, solvers/solver.h): one step on
// y' = lambda y multiplies y by R(z). The same types carry a multistep method's rho and
// sigma and a partitioned method's step-matrix trace. The experiments draw and test
// with them (experiments/metrics/stability_functions.h).
#pragma once

#include <complex>
#include <vector>

namespace solverlab {

using Complex = std::complex<double>;

// A real polynomial, coefficients from z^0 up; no coefficients: not declared.
struct Polynomial {
  std::vector<double> c = {};
  Complex operator()(Complex z) const;
  bool empty() const { return c.empty(); }
};
Polynomial operator+(const Polynomial& a, const Polynomial& b);
Polynomial operator*(const Polynomial& a, const Polynomial& b);
Polynomial operator*(double s, const Polynomial& a);
Polynomial scaled_argument(const Polynomial& a, double s);  // p(s z)
Polynomial taylor_exp(int degree);                          // 1 + z + ... + z^n/n!

struct RationalFunction {
  Polynomial p = {}, q = {{1.0}};
  Complex operator()(Complex z) const { return p(z) / q(z); }
};
RationalFunction square(const RationalFunction& r);
// R(z/2)^2: two half steps of the method of R (GSL's step doubling).
RationalFunction half_step_twice(const RationalFunction& r);

}  // namespace solverlab
