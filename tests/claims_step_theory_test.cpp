// The theory behind the expectations of implicit-larger-steps and smaller-steps-fix-blowups
// (experiments/claims/), checked on the oscillator (omega = 1) where it has closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {
namespace {

// Euler multiplies E by 1 + h^2 per step: the gain over T is (1 + h^2)^(T/h) - 1, ~ T h.
TEST(ClaimStepTheory, EulerGainOverAFixedHorizon) {
  const double t = 10;
  for (double h : {0.1, 0.01, 0.001}) {
    const double theory = std::pow(1 + h * h, t / h) - 1;
    EXPECT_NEAR(energy_growth("harmonic", {}, "euler", h, t), theory, 1e-9 * (1 + theory)) << h;
  }
  EXPECT_NEAR(energy_growth("harmonic", {}, "euler", 0.001, t) / 0.001, t, 0.01 * t);  // gain / h -> T
}

// At small h the phase error dominates the second-order pair: midpoint's is T h^2/6,
// implicit midpoint's T h^2/12 (arg R = 2 atan(h/2)), so their errors differ by 2 and the
// dt for a target by sqrt 2. The first-order pair has the same phase error and amplitude
// factors (1 + h^2)^(+-N/2): errors e^a - 1 and 1 - e^-a, a ~ T h/2, whose ratio -> 1.
TEST(ClaimStepTheory, SameOrderErrorConstantsOnTheOscillator) {
  const double t = 10, h = 0.001;
  const double midpoint = global_error("harmonic", {}, "midpoint", h, t);
  const double implicit_midpoint = global_error("harmonic", {}, "implicit-midpoint", h, t);
  EXPECT_NEAR(midpoint / implicit_midpoint, 2, 0.02);
  const double a = t / (2 * h) * std::log1p(h * h);
  const double euler = global_error("harmonic", {}, "euler", h, t);
  const double implicit_euler = global_error("harmonic", {}, "implicit-euler", h, t);
  EXPECT_NEAR(euler / implicit_euler, std::expm1(a) / -std::expm1(-a), 0.02);
}

}  // namespace
}  // namespace solverlab
