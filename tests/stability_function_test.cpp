// One step of a one-step solver on y' = lambda y (problem dahlquist) multiplies y by its
// stability function R(z), z = h lambda. The expected R(z) below is written from each
// method's update formula (solver files' headers), not from the code, and must match one
// step of the code to 1e-13 relative. Solvers without a formula here (a newly registered
// one) still get the generic check that R(z) - e^z = O(z^(p+1)) for their declared order p.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <map>

#include "experiments/metrics/stability_functions.h"
#include "tests/test_problems.h"

namespace solverlab {
namespace {

using cplx = std::complex<double>;
using StabilityFunction = std::function<cplx(cplx)>;

cplx taylor(cplx z, int terms) {  // 1 + z + ... + z^terms/terms!
  cplx sum = 1, term = 1;
  for (int k = 1; k <= terms; ++k) sum += (term *= z / double(k));
  return sum;
}

// backwind-euler: s2 = (1 + z) s1, then k times s3 = (1 - z) s2, s2 += (s1 - s3)/2.
cplx backwind_euler(cplx z, int k) {
  cplx r = 1.0 + z;
  for (int i = 0; i < k; ++i) r += (1.0 - (1.0 - z) * r) / 2.0;
  return r;
}
// backwind-midpoint: forward midpoint, then k times s3 = backward midpoint of s2 (the
// midpoint rule with -h: factor 1 - z + z^2/2), s2 -= (s3 - s1)/2.
cplx backwind_midpoint(cplx z, int k) {
  cplx r = taylor(z, 2);
  for (int i = 0; i < k; ++i) r -= ((1.0 - z + z * z / 2.0) * r - 1.0) / 2.0;
  return r;
}
cplx implicit_midpoint(cplx z) { return (1.0 + z / 2.0) / (1.0 - z / 2.0); }
cplx gauss2(cplx z) { return (1.0 + z / 2.0 + z * z / 12.0) / (1.0 - z / 2.0 + z * z / 12.0); }

const std::map<std::string, StabilityFunction>& formulas() {
  static const std::map<std::string, StabilityFunction> table = {
      {"euler", [](cplx z) { return taylor(z, 1); }},
      {"midpoint", [](cplx z) { return taylor(z, 2); }},
      {"rk3", [](cplx z) { return taylor(z, 3); }},
      {"rk4", [](cplx z) { return taylor(z, 4); }},
      {"backwind-euler", [](cplx z) { return backwind_euler(z, 1); }},
      {"backwind-euler:iterations=0", [](cplx z) { return backwind_euler(z, 0); }},
      {"backwind-euler:iterations=3", [](cplx z) { return backwind_euler(z, 3); }},
      {"backwind-midpoint", [](cplx z) { return backwind_midpoint(z, 1); }},
      {"backwind-midpoint:iterations=4", [](cplx z) { return backwind_midpoint(z, 4); }},
      {"implicit-euler", [](cplx z) { return 1.0 / (1.0 - z); }},
      {"implicit-midpoint", implicit_midpoint},
      // References: odeint's steppers are the textbook methods; GSL's rk4, rk2imp and
      // rk4imp return two half steps (step doubling, docs/library-traps.md).
      {"odeint-euler", [](cplx z) { return taylor(z, 1); }},
      {"odeint-rk4", [](cplx z) { return taylor(z, 4); }},
      {"gsl-rk4", [](cplx z) { return std::pow(taylor(z / 2.0, 4), 2); }},
      {"gsl-rk2imp", [](cplx z) { return std::pow(implicit_midpoint(z / 2.0), 2); }},
      {"gsl-rk4imp", [](cplx z) { return std::pow(gauss2(z / 2.0), 2); }},
  };
  return table;
}

// R(z) from one step of the code: y0 = 1, h = 1, lambda = z (one_step_factor).
cplx one_step(const std::string& spec, cplx z) {
  const auto r = one_step_factor(spec, z);
  EXPECT_TRUE(r) << spec << " at z=" << z << ": the step failed or is not finite";
  return r.value_or(cplx(std::nan(""), std::nan("")));
}

bool applies(const std::string& spec) {
  auto solver = make_solver(spec);
  return solver->is_one_step() && !solver->is_adaptive() && !solver->properties().needs_mechanical;
}

TEST(StabilityFunction, OneStepEqualsTheMethodsFormula) {
  const cplx zs[] = {{-0.5, 0}, {0.3, 0.8}, {-1.2, 0.4}, {0, 2}, {-2.5, 0}, {-0.1, -1.7}};
  int checked = 0;
  for (const auto& [spec, R] : formulas()) {
    bool registered = false;
    for (const auto& e : solver_registry()) registered |= e.name == spec.substr(0, spec.find(':'));
    if (!registered) continue;  // a reference not yet registered
    for (cplx z : zs) {
      const cplx expected = R(z), got = one_step(spec, z);
      EXPECT_LE(std::abs(got - expected), 1e-13 * std::abs(expected))
          << spec << " at z=" << z << ": got " << got << ", formula " << expected;
    }
    ++checked;
  }
  EXPECT_GE(checked, 11);  // every hand-written one-step solver at least
}

// Every registered one-step solver, with a formula above or not: the local error
// |R(z) - e^z| ~ C |z|^(p+1), so halving z divides it by 2^(p+1).
TEST(StabilityFunction, LocalErrorMatchesDeclaredOrder) {
  for (const auto& e : solver_registry()) {
    if (!applies(e.name)) continue;
    const int p = make_solver(e.name)->order();
    for (double angle : {2.0, 2.8}) {  // two directions in the left half-plane
      const cplx z = std::polar(0.02, angle);
      const double big = std::abs(one_step(e.name, z) - std::exp(z));
      const double small = std::abs(one_step(e.name, z / 2.0) - std::exp(z / 2.0));
      EXPECT_NEAR(std::log2(big / small), p + 1, 0.2) << e.name << " at angle " << angle;
    }
  }
}

}  // namespace
}  // namespace solverlab
