// The stability criterion (experiments/metrics/stability.h) run by run: a dt just below a
// method's limit is stable and just above is unstable, whatever a bounded oscillation does
// meanwhile; a numerical failure is recorded as such, never as an instability; and the
// limits from theory (stability_theory.h) are the textbook ones. Expected limits are the
// roots of |R| = 1 from the methods' formulas (Hairer & Wanner II, IV.2).
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/metrics/stability.h"
#include "experiments/metrics/stability_theory.h"

namespace solverlab {
namespace {

const std::vector<std::string> real_axis = {"lambda_re=-1", "lambda_im=0"};
const std::vector<std::string> imaginary_axis = {"lambda_re=0", "lambda_im=1"};

struct Flip {
  std::string problem;
  std::vector<std::string> settings;
  std::string solver;
  double limit;  // omega dt (harmonic, omega = 1) or |z| (dahlquist, |lambda| = 1)
};

class StabilityFlip : public ::testing::TestWithParam<Flip> {};

TEST_P(StabilityFlip, JustBelowIsStableJustAboveIsNot) {
  const Flip& f = GetParam();
  const StabilityRequest rq{f.problem, f.settings, f.solver};
  const StepVerdict below = stability_run(rq, 0.995 * f.limit);
  const StepVerdict above = stability_run(rq, 1.005 * f.limit);
  EXPECT_EQ(below.verdict, RunVerdict::stable) << "growth per step " << below.growth << " " << below.failure;
  EXPECT_EQ(above.verdict, RunVerdict::unstable) << "growth per step " << above.growth;
}

INSTANTIATE_TEST_SUITE_P(
    Methods, StabilityFlip,
    ::testing::Values(
        Flip{"dahlquist", real_axis, "euler", 2.0},                   // R = 1 + z
        Flip{"dahlquist", real_axis, "rk4", 2.785293563},             // root of R(-x) = -1
        Flip{"dahlquist", real_axis, "rk3", 2.512745327},
        Flip{"dahlquist", real_axis, "ab2", 1.0},                     // zeta = -1 at z = -1
        Flip{"dahlquist", imaginary_axis, "rk4", 2 * std::sqrt(2.0)},  // |R(iy)|^2 = 1 - y^6/72 + y^8/576
        Flip{"harmonic", {}, "rk3", std::sqrt(3.0)},                  // |R(iy)|^2 = 1 - y^4/12 + y^6/36
        // trace of the step matrix 2 - (w h)^2, det 1: |trace| <= 2 up to w h = 2. Below it the
        // energy error swings by O(w h) (it would trip an 'energy error > 1' test), bounded.
        Flip{"harmonic", {}, "symplectic-euler", 2.0},
        Flip{"harmonic", {}, "velocity-verlet", 2.0}),
    [](const auto& info) {
      std::string name = info.param.solver + "_" + info.param.problem + "_" + std::to_string(info.index);
      for (char& c : name) if (c == '-') c = '_';
      return name;
    });

// A symplectic method's large but bounded energy swing is not growth: at w h = 1.9 the
// growth per step reads ~0.
TEST(StabilityCriterion, BoundedEnergySwingIsNotGrowth) {
  const StepVerdict v = stability_run({"harmonic", {}, "symplectic-euler"}, 1.9);
  EXPECT_EQ(v.verdict, RunVerdict::stable);
  EXPECT_LT(std::abs(v.growth), 1e-5);
}

// Euler on the imaginary axis: |R(iy)|^2 = 1 + y^2, growth ln(1 + y^2)/2 per step at every y,
// so its 'limit' is where that crosses the threshold, and it is flagged as no interval.
TEST(StabilityCriterion, EulerOnTheImaginaryAxisHasNoInterval) {
  const Stability s = stability({"dahlquist", imaginary_axis, "euler"});
  ASSERT_TRUE(s.max_stable_dt);
  EXPECT_TRUE(s.no_interval);
  const double crossing = std::sqrt(std::exp(2 * stability_growth_threshold) - 1);
  EXPECT_NEAR(*s.max_stable_dt, crossing, 0.01 * crossing);
  ASSERT_TRUE(s.growth_at_half);
  const double half = 0.5 * *s.max_stable_dt;
  EXPECT_NEAR(*s.growth_at_half, 0.5 * std::log(1 + half * half), 0.05 * 0.5 * std::log(1 + half * half));
  EXPECT_NE(s.verdict.find("no stability interval"), std::string::npos) << s.verdict;
}

// A-stable methods report no limit, with the reason from their R(z).
TEST(StabilityCriterion, AStableMethodsReportNoLimitAndWhy) {
  for (const std::string solver : {"implicit-euler", "implicit-midpoint"}) {
    const Stability s = stability({"dahlquist", real_axis, solver});
    EXPECT_TRUE(s.limit_above_search) << solver;
    EXPECT_NE(s.verdict.find("none found up to"), std::string::npos) << s.verdict;
    EXPECT_NE(s.verdict.find("A-stable"), std::string::npos) << s.verdict;
  }
}

// The theory's extents, from the closed forms: the textbook values, 0 where |R| > 1 just past
// the origin however slightly (backwind-midpoint k = 1: |R(iy)|^2 = 1 + y^6/8 + ..., which a
// grid test with a 1e-12 tolerance read as an interval of 0.0159), infinity where A-stable.
TEST(StabilityTheory, ExtentsFromTheClosedForms) {
  const auto limit = [](const std::string& solver, const std::vector<std::string>& settings) {
    return theory_limit(solver, "dahlquist", settings)->value;
  };
  EXPECT_NEAR(limit("euler", real_axis), 2.0, 1e-9);
  EXPECT_NEAR(limit("rk3", real_axis), 2.512745327, 1e-8);
  EXPECT_NEAR(limit("rk4", real_axis), 2.785293563, 1e-8);
  EXPECT_NEAR(limit("rk3", imaginary_axis), std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(limit("rk4", imaginary_axis), 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(limit("ab2", real_axis), 1.0, 1e-9);
  EXPECT_EQ(limit("ab2", imaginary_axis), 0);
  EXPECT_EQ(limit("euler", imaginary_axis), 0);
  EXPECT_EQ(limit("midpoint", imaginary_axis), 0);
  EXPECT_EQ(limit("backwind-midpoint:iterations=1", imaginary_axis), 0);
  EXPECT_TRUE(std::isinf(limit("implicit-midpoint", imaginary_axis)));
  EXPECT_TRUE(std::isinf(limit("implicit-euler", real_axis)));
  const auto harmonic = theory_limit("symplectic-euler", "harmonic", {});
  ASSERT_TRUE(harmonic);
  EXPECT_EQ(harmonic->value, 2.0);
  EXPECT_EQ(harmonic->source, "step matrix");
  EXPECT_FALSE(theory_limit("rk4", "rope-chain", {}));
}

}  // namespace
}  // namespace solverlab
