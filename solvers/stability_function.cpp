#include "solvers/stability_function.h"

#include <algorithm>

namespace solverlab {

Complex Polynomial::operator()(Complex z) const {
  Complex sum = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) sum = sum * z + *it;
  return sum;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  Polynomial r{std::vector<double>(std::max(a.c.size(), b.c.size()), 0.0)};
  for (size_t i = 0; i < a.c.size(); ++i) r.c[i] += a.c[i];
  for (size_t i = 0; i < b.c.size(); ++i) r.c[i] += b.c[i];
  return r;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Polynomial r{std::vector<double>(a.c.size() + b.c.size() - 1, 0.0)};
  for (size_t i = 0; i < a.c.size(); ++i)
    for (size_t j = 0; j < b.c.size(); ++j) r.c[i + j] += a.c[i] * b.c[j];
  return r;
}

Polynomial operator*(double s, const Polynomial& a) {
  Polynomial r = a;
  for (double& x : r.c) x *= s;
  return r;
}

Polynomial scaled_argument(const Polynomial& a, double s) {
  Polynomial r = a;
  double power = 1;
  for (double& x : r.c) x *= power, power *= s;
  return r;
}

Polynomial taylor_exp(int degree) {
  Polynomial r{{1.0}};
  for (int k = 1; k <= degree; ++k) r.c.push_back(r.c.back() / k);
  return r;
}

RationalFunction square(const RationalFunction& r) { return {r.p * r.p, r.q * r.q}; }

RationalFunction half_step_twice(const RationalFunction& r) {
  return square({scaled_argument(r.p, 0.5), scaled_argument(r.q, 0.5)});
}

}  // namespace solverlab
