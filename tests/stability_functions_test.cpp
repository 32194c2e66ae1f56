// The analytic stability functions (experiments/metrics/stability_functions.h) against one step
// of the code, both ways: the curve |R| = 1 computed from each formula must be |R| = 1 for
// the code's measured R too; and the measured region map of the stability-regions
// experiment must classify points whose |R| the test computes from the methods' textbook
// formulas, written here, on the right side of |R| = 1.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/metrics/stability_functions.h"
#include "tests/suite_case.h"

namespace solverlab {
namespace {

const Box everywhere{-50, 50, -50, 50};

TEST(StabilityFunctions, BoundaryLocusIsUnitModulusForTheCode) {
  int solvers = 0;
  for (const auto& spec : one_step_solvers()) {
    const auto r = known_stability_function(spec);
    if (!r) continue;
    ++solvers;
    const auto curve = unit_modulus_curve(*r, 48, everywhere);
    EXPECT_GE(curve.size(), 40u) << spec;
    for (Complex z : curve) {
      EXPECT_NEAR(std::abs((*r)(z)), 1.0, 1e-10) << spec << " formula at z=" << z;
      const auto measured = one_step_factor(spec, z);
      ASSERT_TRUE(measured) << spec << " at z=" << z;
      EXPECT_NEAR(std::abs(*measured), 1.0, 1e-10) << spec << " code at z=" << z;
    }
  }
  EXPECT_GE(solvers, 13);  // 8 hand-written one-step solvers, 5 library ones
}

// A polynomial of degree d takes every value e^(i theta) d times: d roots per theta.
TEST(StabilityFunctions, PolynomialCurveHasDegreeManyPointsPerTheta) {
  EXPECT_EQ(unit_modulus_curve(*known_stability_function("rk4"), 10, everywhere).size(), 40u);
  EXPECT_EQ(unit_modulus_curve(*known_stability_function("gsl-rk4"), 10, everywhere).size(), 80u);
  // implicit Euler: |1 - z| = 1, the circle of radius 1 about z = 1.
  for (Complex z : unit_modulus_curve(*known_stability_function("implicit-euler"), 16, everywhere))
    EXPECT_NEAR(std::abs(z - 1.0), 1.0, 1e-12);
}

TEST(StabilityFunctions, BackwindFormulasFollowTheTheory) {
  // k = 1 is Heun: 1 + z + z^2/2 exactly.
  const auto heun = known_stability_function("backwind-euler:iterations=1");
  ASSERT_TRUE(heun);
  ASSERT_EQ(heun->p.c.size(), 3u);
  EXPECT_DOUBLE_EQ(heun->p.c[0], 1);
  EXPECT_DOUBLE_EQ(heun->p.c[1], 1);
  EXPECT_DOUBLE_EQ(heun->p.c[2], 0.5);
  // Inside the contraction discs the iterations tend to the implicit fixed points.
  const Complex z(-0.5, 0.3);
  EXPECT_NEAR(std::abs((*known_stability_function("backwind-euler:iterations=60"))(z) - 1.0 / (1.0 - z)), 0, 1e-12);
  EXPECT_NEAR(std::abs((*known_stability_function("backwind-midpoint:iterations=60"))(z) -
                       1.0 / (1.0 - z + z * z / 2.0)), 0, 1e-12);
  EXPECT_FALSE(known_stability_function("ab2"));
}

// Stability intervals from the textbook: euler and Heun 2 on the real axis; rk4 2.7853 on
// the real axis and 2 sqrt 2 on the imaginary one, rk3 sqrt 3; none on the imaginary axis
// for euler and Heun (|R(iy)| > 1 for every y > 0); implicit Euler unbounded.
TEST(StabilityFunctions, ExtentsMatchTheTextbookIntervals) {
  const Complex real{-1, 0}, imaginary{0, 1};
  EXPECT_NEAR(stability_extent("euler", real, 8), 2.0, 1e-5);
  EXPECT_NEAR(stability_extent("backwind-euler", real, 8), 2.0, 1e-5);
  EXPECT_NEAR(stability_extent("rk4", real, 8), 2.785293563, 1e-5);
  EXPECT_NEAR(stability_extent("rk4", imaginary, 8), 2 * std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(stability_extent("rk3", imaginary, 8), std::sqrt(3.0), 1e-5);
  EXPECT_EQ(stability_extent("euler", imaginary, 8), 0);
  EXPECT_EQ(stability_extent("backwind-euler", imaginary, 8), 0);
  // |R(iy)|^2 = 1 + y^6/8 + y^8/64 > 1 for every y > 0 (backwind-midpoint k = 1).
  EXPECT_EQ(stability_extent("backwind-midpoint:iterations=1", imaginary, 8), 0);
  EXPECT_EQ(stability_extent("implicit-euler", real, 8), 8);
}

// The measured grid (quick: 81 x 81, spacing 0.1, so these z are grid points).
bool grid_stable(const std::vector<CsvRow>& rows, Complex z) {
  for (const auto& r : rows)
    if (std::abs(std::stod(r[0]) - z.real()) < 1e-9 && std::abs(std::stod(r[1]) - z.imag()) < 1e-9)
      return r[4] == "1";
  ADD_FAILURE() << "z=" << z << " is not a grid point";
  return false;
}

TEST(StabilityRegions, MeasuredGridClassifiesKnownPoints) {
  const auto euler = testing::run_case("stability-regions", "stability-regions/euler");
  ASSERT_EQ(euler.size(), 81u * 121u);  // --quick: spacing 0.1 over [-6, 2] x [-6, 6]
  EXPECT_TRUE(grid_stable(euler, {-1, 0}));    // R = 0
  EXPECT_TRUE(grid_stable(euler, {-1, 0.9}));  // |R| = 0.9
  EXPECT_FALSE(grid_stable(euler, {-2.5, 0})); // |R| = 1.5
  EXPECT_FALSE(grid_stable(euler, {0, 0.5}));  // |R|^2 = 1.25
  const auto rk4 = testing::run_case("stability-regions", "stability-regions/rk4");
  // R(2i) = 1 + 2i - 2 - 8i/6 + 16/24 = -1/3 + 2i/3, |R| = sqrt(5)/3 < 1.
  const Complex y(0, 2);
  const Complex r = 1.0 + y + y * y / 2.0 + y * y * y / 6.0 + y * y * y * y / 24.0;
  ASSERT_NEAR(std::abs(r), std::sqrt(5.0) / 3, 1e-15);
  EXPECT_TRUE(grid_stable(rk4, y));
  EXPECT_FALSE(grid_stable(rk4, {0, 3}));     // beyond 2 sqrt 2
  EXPECT_FALSE(grid_stable(rk4, {-2.9, 0}));  // beyond 2.785
  const auto implicit = testing::run_case("stability-regions", "stability-regions/implicit-euler");
  EXPECT_TRUE(grid_stable(implicit, {-6, 4}));
  EXPECT_FALSE(grid_stable(implicit, {1.5, 0}));  // |1/(1 - 1.5)| = 2
  // Far outside the grid: R(-100) = 1/101.
  EXPECT_NEAR(std::abs(*one_step_factor("implicit-euler", {-100, 0})), 1.0 / 101, 1e-14);
}

}  // namespace
}  // namespace solverlab
