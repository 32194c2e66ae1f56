// The velocity-scaling helper of velocity-scaling-fixes-blowups (experiments/claims/
// velocity_scaling.h) on the oscillator x'' = -x, E = (x^2 + v^2)/2, where every answer
// has a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/claims/velocity_scaling.h"
#include "problems/registry.h"
#include "support/errors.h"

namespace solverlab {
namespace {

// v is scaled to sqrt(2 E0 - x^2) when x^2 < 2 E0, to 0 when not (the growth is limited).
TEST(ClaimVelocityScaling, ScalesToTheEnergyShell) {
  auto p = make_problem("harmonic");
  const double h = 0.1;
  State s{{h, 1.0}};  // euler's first step from (0, 1): E = (1 + h^2)/2
  scale_velocities_to_energy(*p, s, 0.5);
  EXPECT_DOUBLE_EQ(s[0], h);
  EXPECT_NEAR(s[1], std::sqrt(1 - h * h), 1e-15);
  State negative{{0.6, -2.0}};  // the sign of v is kept
  scale_velocities_to_energy(*p, negative, 0.5);
  EXPECT_NEAR(negative[1], -std::sqrt(1 - 0.36), 1e-15);
  State outside{{1.1, 0.3}};  // PE = 0.605 > E0: no scaling reaches E0
  scale_velocities_to_energy(*p, outside, 0.5);
  EXPECT_EQ(outside[1], 0.0);
}

// From rest euler's step moves no position, so the scaling stops the motion for good:
// the state stays (1, 0) and the error at T is max(|1 - cos T|, |sin T|).
TEST(ClaimVelocityScaling, EulerFromRestStandsStill) {
  auto p = make_problem("harmonic");
  for (double dt : {0.1, 0.01}) {
    const ScaledRun run = velocity_scaled_run(*p, "euler", dt, 10);
    ASSERT_FALSE(run.failed);
    EXPECT_EQ(run.final_state[0], 1.0);
    EXPECT_EQ(run.final_state[1], 0.0);
    EXPECT_EQ(run.max_abs_rel_energy, 0.0);
    EXPECT_NEAR(run.error, std::max(std::abs(1 - std::cos(10.0)), std::abs(std::sin(10.0))), 1e-12) << dt;
  }
}

// Away from the turning points (x = sin t < 1 up to t = 1) the energy is held to round-off,
// and the motion still converges: the error at T = 1 falls with dt.
TEST(ClaimVelocityScaling, HoldsTheEnergyOfAMovingStart) {
  auto p = make_problem("harmonic", {"x0=0", "v0=1"});
  const ScaledRun coarse = velocity_scaled_run(*p, "euler", 0.01, 1);
  const ScaledRun fine = velocity_scaled_run(*p, "euler", 0.001, 1);
  EXPECT_LT(coarse.max_abs_rel_energy, 1e-14);
  EXPECT_LT(fine.max_abs_rel_energy, 1e-14);
  EXPECT_LT(fine.error, coarse.error / 5);
  EXPECT_THROW(velocity_scaled_run(*p, "euler", 0.3, 1), UsageError);  // not whole steps of T
}

}  // namespace
}  // namespace solverlab
