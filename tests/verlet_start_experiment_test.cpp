// The verlet-start experiment's measurements against theory on harmonic (w = 1, x0 = 1):
//   the motionless start q0 = q1 makes the first step q2 = q1 + h^2 a1, whose error against
//   cos h = 1 - h^2/2 + h^4/24 - ... is (h^2/2)|a0| + h^4/24 + O(h^6); the extrapolated start
//   makes it 1 - h^2/2, off by h^4/24 only;
//   the whole motionless trajectory solves q_{n+1} = (2 - h^2) q_n - q_{n-1}, q_{-1} = q_0 = 1,
//   so q_n = cos(n th) - tan(th/2) sin(n th) with cos th = 1 - h^2/2, for v0 = 0 and v0 = 1
//   alike (the start never reads v0), against the exact x0 cos t + v0 sin t;
//   the fitted orders: 2 for velocity Verlet and start=extrapolate, 1 for start=motionless
//   from rest, none for start=motionless with v0 = 1 (its error stays ~ |cos T| = 0.84 at T = 10).
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/verlet_start_experiment.h"
#include "problems/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

constexpr double h = 0.05;

StartTrace harmonic_trace(const std::string& solver, const std::vector<std::string>& settings = {}) {
  auto p = make_problem("harmonic", settings);
  return trace_against_exact(*p, solver, h, 10, 1);
}

TEST(VerletStartExperiment, FirstStepErrorIsHalfHSquaredTimesA0ForMotionless) {
  const StartTrace motionless = harmonic_trace("position-verlet:start=motionless");
  const StartTrace extrapolate = harmonic_trace("position-verlet:start=extrapolate");
  ASSERT_GE(motionless.samples.size(), 2u);
  ASSERT_EQ(motionless.samples[1].step, 1);
  const double a0 = 1;  // |a(0)| = w^2 x0
  EXPECT_NEAR(motionless.samples[1].position_error, h * h / 2 * a0 + std::pow(h, 4) / 24, std::pow(h, 6) / 100);
  EXPECT_NEAR(extrapolate.samples[1].position_error, std::pow(h, 4) / 24, std::pow(h, 6) / 100);
}

TEST(VerletStartExperiment, MotionlessFollowsTheClosedFormStormerSolution) {
  const double theta = std::acos(1 - h * h / 2), b = std::tan(theta / 2);
  for (const double v0 : {0.0, 1.0}) {
    const StartTrace tr = harmonic_trace("position-verlet:start=motionless", {"v0=" + format_number(v0)});
    ASSERT_FALSE(tr.run.failed);
    ASSERT_EQ(tr.samples.back().step, 200);
    for (const auto& s : tr.samples) {
      const double n = double(s.step);
      const double q = std::cos(n * theta) - b * std::sin(n * theta);
      EXPECT_NEAR(s.position_error, std::abs(q - (std::cos(s.t) + v0 * std::sin(s.t))), 1e-11)
          << "v0 = " << v0 << ", step " << s.step;
    }
  }
}

TEST(VerletStartExperiment, FittedOrdersAreTheTheorysOnes) {
  const auto scenes = start_scenes();
  ASSERT_GE(scenes.size(), 2u);
  ASSERT_EQ(scenes[0].scene.label(), "harmonic v0=0");
  ASSERT_EQ(scenes[1].scene.label(), "harmonic v0=1");
  const auto order = [&](const StartScene& s, const std::string& solver) {
    return start_convergence(s, solver, 5);
  };
  for (const auto* solver : {"velocity-verlet", "position-verlet:start=extrapolate"})
    for (const auto& s : {scenes[0], scenes[1]}) {
      const Convergence c = order(s, solver);
      ASSERT_TRUE(c.order) << solver << " on " << s.scene.label();
      EXPECT_NEAR(*c.order, 2, 0.1) << solver << " on " << s.scene.label();
    }
  const Convergence rest = order(scenes[0], "position-verlet:start=motionless");
  ASSERT_TRUE(rest.order);
  EXPECT_NEAR(*rest.order, 1, 0.1);
  const Convergence moving = order(scenes[1], "position-verlet:start=motionless");
  EXPECT_FALSE(moving.order);
  // The state misses v0 sin t in x and v0 cos t in v: max-norm error ~ max(|sin T|, |cos T|).
  for (double e : moving.errors) EXPECT_NEAR(e, std::abs(std::cos(10.0)), 0.1);
  EXPECT_EQ(order_text(moving).rfind("none (", 0), 0u) << order_text(moving);
  EXPECT_NEAR(std::stod(order_text(rest)), *rest.order, 0.005);
}

// Without a fitted order the table names each end's error beside its own dt, and says so
// when the error does not fall as dt shrinks (the motionless start on a moving scene),
// and not when it does.
TEST(VerletStart, OrderTextPairsEachErrorWithItsOwnDt) {
  Convergence grows;
  grows.dts = {0.02, 0.002, 0.0002};  // decreasing, as converge() returns them
  grows.errors = {54, 700, 4800};
  EXPECT_EQ(order_text(grows), "none (error 4.8e+03 at dt 0.0002, 54 at dt 0.02: it does not fall as dt shrinks)");
  Convergence falls = grows;
  falls.errors = {0.5, 0.3, 0.2};
  EXPECT_EQ(order_text(falls), "none (error 0.2 at dt 0.0002, 0.5 at dt 0.02)");
  falls.errors[2] = std::nan("");
  EXPECT_EQ(order_text(falls), "none (error 0.3 at dt 0.002, 0.5 at dt 0.02; some runs stopped)");
}

}  // namespace
}  // namespace solverlab
