// The stability experiment's measured limits against each method's theory. The expected
// limit is computed here, independently of the code's stability functions and theory
// limits (stability_functions.cpp, stability_theory.cpp): from each method's update
// formula (the solver files' headers), as the first s > 0 where the amplification along
// the ray z = s d exceeds 1 (the library's grid-and-bisection search, first_failure). On the linear
// scenes a measured limit must agree with it to 0.5 %; a method with no interval must say so, and an A-stable one
// must report no limit, with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <ostream>
#include <string>

#include "experiments/experiment.h"
#include "experiments/metrics/stability.h"
#include "experiments/metrics/stability_theory.h"
#include "problems/registry.h"
#include "solvers/registry.h"

namespace solverlab {
namespace {

using cplx = std::complex<double>;
// The largest |eigenvalue| of the method's step on y' = lambda y (one-step: |R(z)|), or of
// its step matrix on x'' = -x (z = i h).
using Amplification = std::function<double(cplx)>;
constexpr double infinity = std::numeric_limits<double>::infinity();

cplx taylor(cplx z, int terms) {  // 1 + z + ... + z^terms/terms!
  cplx sum = 1, term = 1;
  for (int k = 1; k <= terms; ++k) sum += (term *= z / double(k));
  return sum;
}
Amplification explicit_rk(int stages) {
  return [stages](cplx z) { return std::abs(taylor(z, stages)); };
}
// ab2: y2 = y1 + h (3/2 f1 - 1/2 f0), characteristic polynomial zeta^2 - (1 + 3z/2) zeta + z/2.
double ab2(cplx z) {
  const cplx b = 1.0 + 1.5 * z, root = std::sqrt(b * b - 2.0 * z);
  return std::max(std::abs(0.5 * (b + root)), std::abs(0.5 * (b - root)));
}
// A 2x2 step matrix's spectral radius from its trace and determinant (closed form: near a
// double eigenvalue a numerical eigen-solver is only sqrt(eps) accurate).
double spectral_radius(double trace, double det) {
  const double disc = trace * trace - 4 * det;
  if (disc <= 0) return std::sqrt(det);
  return std::max(std::abs(trace + std::sqrt(disc)), std::abs(trace - std::sqrt(disc))) / 2;
}
// On x'' = -x with state [q; v], z = i h:
//   symplectic-euler  v2 = v1 - h q1, q2 = q1 + h v2:          [[1 - h^2, h], [-h, 1]]
//   velocity-verlet   q2 = q1 + h v1 - h^2 q1/2, v2 = v1 - h (q1 + q2)/2:
//                     [[1 - h^2/2, h], [-h (1 - h^2/4), 1 - h^2/2]]
//   position-verlet   q2 = 2 q1 - q0 - h^2 q1: companion [[2 - h^2, -1], [1, 0]]
double symplectic_euler(cplx z) {
  const double h = z.imag();
  return spectral_radius((1 - h * h) + 1, (1 - h * h) * 1 + h * h);
}
double velocity_verlet(cplx z) {
  const double h = z.imag(), d = 1 - h * h / 2;
  return spectral_radius(2 * d, d * d + h * h * (1 - h * h / 4));
}
double position_verlet(cplx z) {
  const double h = z.imag();
  return spectral_radius(2 - h * h, 1);
}

// The first s where the amplification exceeds 1 (to 1e-14: round-off, not a property);
// 0 when already at s = 0.01 (no interval), infinity when never up to s = 8. The search is
// the library's (first_failure: a grid of 0.01 and bisection); what it searches is written
// here from the update formulas.
double expected_limit(const Amplification& amplification, cplx d) {
  return first_failure([&](double s) { return amplification(s * d) <= 1 + 1e-14; });
}

struct Expectation {
  std::string solver;
  Amplification amplification;
};
void PrintTo(const Expectation& e, std::ostream* os) { *os << e.solver; }

const std::vector<Expectation>& one_step_and_ab2() {
  static const std::vector<Expectation> all = {
      {"euler", explicit_rk(1)},
      {"midpoint", explicit_rk(2)},
      {"rk3", explicit_rk(3)},
      {"rk4", explicit_rk(4)},
      {"ab2", ab2},
      {"odeint-rk4", explicit_rk(4)},
      // GSL's rk4 returns two half steps (docs/library-traps.md): R(z/2)^2.
      {"gsl-rk4", [](cplx z) { return std::norm(taylor(z / 2.0, 4)); }},
      // backwind-midpoint (k = 1): forward midpoint, then s2 -= (B s2 - s1)/2 with B the
      // backward midpoint factor 1 - z + z^2/2; |R(iy)|^2 = 1 + y^6/8 + ...
      {"backwind-midpoint",
       [](cplx z) {
         const cplx r = taylor(z, 2);
         return std::abs(r - ((1.0 - z + z * z / 2.0) * r - 1.0) / 2.0);
       }},
      {"implicit-euler", [](cplx z) { return std::abs(1.0 / (1.0 - z)); }},
      {"implicit-midpoint", [](cplx z) { return std::abs((1.0 + z / 2.0) / (1.0 - z / 2.0)); }},
  };
  return all;
}

// One row of the stability experiment (quick), read by column name.
struct Row {
  CsvTable table;
  std::string text(const std::string& column) const {  // "(no column X)" when absent
    return table.column(column) < 0 ? "(no column " + column + ")" : table.record(table.rows.at(0)).text(column);
  }
  double number(const std::string& column) const { return table.record(table.rows.at(0)).number(column); }
};
Row stability_row(const std::string& scene, const std::string& solver) {
  Row row;
  const std::string id = "stability/" + scene + "/" + solver;
  for (const auto& c : find_experiment("stability").cases(SuiteConfig{true}))
    if (c.id == id) {
      row.table.name = "stability";
      row.table.header = c.header;
      row.table.rows = c.run();
    }
  if (row.table.rows.size() != 1) ADD_FAILURE() << "no single row for " << id;
  return row;
}

struct Scene {
  std::string id;
  cplx direction;  // z = s d
};
const Scene real_axis{"dahlquist_lambda_re=-1_lambda_im=0", {-1, 0}};
const Scene imaginary_axis{"dahlquist_lambda_re=0_lambda_im=1", {0, 1}};
const Scene harmonic{"harmonic", {0, 1}};  // z = i omega h: the limit in omega dt

void expect_agrees_with_theory(const Scene& scene, const Expectation& method) {
  const double expected = expected_limit(method.amplification, scene.direction);
  const Row row = stability_row(scene.id, method.solver);
  if (row.table.rows.size() != 1) return;
  SCOPED_TRACE(method.solver + " on " + scene.id + ", expected " + std::to_string(expected) +
               ", measured " + row.text("omega_max_dt") + ", verdict: " + row.text("verdict"));
  if (std::isinf(expected)) {  // A-stable along the ray: no limit, and why
    EXPECT_EQ(row.text("limit_above_search"), "1");
    EXPECT_NE(row.text("verdict").find("A-stable"), std::string::npos);
  } else if (expected == 0) {  // no interval: growth at every dt, and said so
    EXPECT_EQ(row.text("no_interval"), "1");
    EXPECT_EQ(row.text("theory_omega_max_dt"), "0");
  } else {
    EXPECT_NEAR(row.number("omega_max_dt"), expected, 0.005 * expected);
    if (row.table.column("theory_omega_max_dt") < 0) ADD_FAILURE() << "no theory_omega_max_dt column";
    else EXPECT_NEAR(row.number("theory_omega_max_dt"), expected, 1e-6 * expected);
    EXPECT_EQ(row.text("no_interval") + row.text("limit_above_search") + row.text("bounded_by_failure"), "000");
  }
}

class StabilityLimits : public ::testing::TestWithParam<Expectation> {};

TEST_P(StabilityLimits, RealAxisAgreesWithTheory) { expect_agrees_with_theory(real_axis, GetParam()); }
TEST_P(StabilityLimits, ImaginaryAxisAgreesWithTheory) { expect_agrees_with_theory(imaginary_axis, GetParam()); }

INSTANTIATE_TEST_SUITE_P(Methods, StabilityLimits, ::testing::ValuesIn(one_step_and_ab2()),
                         [](const auto& info) {
                           std::string name = info.param.solver;
                           for (char& c : name) if (c == '-') c = '_';
                           return name;
                         });

class HarmonicLimits : public ::testing::TestWithParam<Expectation> {};

TEST_P(HarmonicLimits, AgreesWithTheory) { expect_agrees_with_theory(harmonic, GetParam()); }

std::vector<Expectation> harmonic_methods() {
  std::vector<Expectation> all = one_step_and_ab2();
  all.push_back({"symplectic-euler", symplectic_euler});
  all.push_back({"velocity-verlet", velocity_verlet});
  all.push_back({"position-verlet", position_verlet});
  return all;
}

INSTANTIATE_TEST_SUITE_P(Methods, HarmonicLimits, ::testing::ValuesIn(harmonic_methods()),
                         [](const auto& info) {
                           std::string name = info.param.solver;
                           for (char& c : name) if (c == '-') c = '_';
                           return name;
                         });

// The independent root-finder above against the textbook values (Hairer & Wanner II, IV.2):
// if it were wrong, the tests above would compare with the wrong number.
TEST(StabilityLimitsTheory, RootsAreTheTextbookValues) {
  EXPECT_NEAR(expected_limit(explicit_rk(1), {-1, 0}), 2.0, 1e-9);
  EXPECT_NEAR(expected_limit(explicit_rk(3), {-1, 0}), 2.512745327, 1e-8);
  EXPECT_NEAR(expected_limit(explicit_rk(4), {-1, 0}), 2.785293563, 1e-8);
  EXPECT_NEAR(expected_limit(explicit_rk(3), {0, 1}), std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(expected_limit(explicit_rk(4), {0, 1}), 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(expected_limit(ab2, {-1, 0}), 1.0, 1e-9);
  EXPECT_NEAR(expected_limit(symplectic_euler, {0, 1}), 2.0, 1e-9);
  EXPECT_EQ(expected_limit(explicit_rk(2), {0, 1}), 0);
  EXPECT_EQ(expected_limit(one_step_and_ab2().back().amplification, {0, 1}), infinity);  // implicit-midpoint
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// Every explicit fixed-step solver that fits a mechanical scene, from the registry.
std::vector<std::string> explicit_mechanical_solvers() {
  std::vector<std::string> names;
  const auto rope = make_problem("rope-chain", {"masses=8", "stiffness=1e4"});
  for (const auto& e : solver_registry()) {
    const auto solver = make_solver(e.name);
    if (solver->is_adaptive() || solver->properties().implicit) continue;
    try {
      check_fits(*solver, *rope);
    } catch (const UsageError&) {
      continue;
    }
    names.push_back(e.name);
  }
  return names;
}

class ConservativeMechanicalLimit : public ::testing::TestWithParam<std::string> {};

// On the undamped rope (a conservative mechanical scene, whose linearisation has modes
// x'' = -w^2 x with w up to omega_max) no explicit method can be stable past its limit on
// the oscillator: the one its R(z), characteristic polynomial or step matrix gives
// (stability_theory.h), or, where a solver declares none, its measured limit on harmonic
// (the oscillator itself). A method with no interval there (limit 0) must say so.
TEST_P(ConservativeMechanicalLimit, NoExplicitMethodExceedsItsLinearLimit) {
  const std::string solver = GetParam();
  const auto theory = theory_limit(solver, "harmonic", {});
  double bound = 0;
  if (theory) {
    bound = theory->value;
  } else {
    const Stability oscillator = stability({"harmonic", {}, solver});
    ASSERT_TRUE(oscillator.omega_max_dt) << oscillator.verdict;
    bound = oscillator.no_interval ? 0 : *oscillator.omega_max_dt;
  }
  const Stability rope = stability({"rope-chain", {"masses=8", "stiffness=1e4"}, solver});
  SCOPED_TRACE(solver + ": linear limit " + std::to_string(bound) + ", rope: " + rope.verdict);
  ASSERT_TRUE(rope.omega_max_dt);
  EXPECT_FALSE(rope.limit_above_search);
  if (bound == 0) EXPECT_TRUE(rope.no_interval);
  else EXPECT_LE(*rope.omega_max_dt, bound * 1.005);
}

INSTANTIATE_TEST_SUITE_P(Registry, ConservativeMechanicalLimit, ::testing::ValuesIn(explicit_mechanical_solvers()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace solverlab
