// The energy experiment's measurement (trace_energy) and decision (classify_drift) against
// what theory says on the harmonic oscillator x'' = -w^2 x, E = v^2/2 + w^2 x^2/2:
//   euler:          E_{n+1} = (1 + w^2 h^2) E_n exactly        -> e_n = (1 + w^2 h^2)^n - 1, GAIN
//   implicit-euler: E_{n+1} = E_n / (1 + w^2 h^2) exactly      -> e_n = (1 + w^2 h^2)^-n - 1, LOSS
//   velocity-verlet conserves v^2/2 + w^2 x^2 (1 - w^2 h^2/4)/2 exactly, so from x0 = 1, v0 = 0
//     e_n = -(w h)^2 (1 - x_n^2)/4 in [-(w h)^2/4, 0]: BOUNDED, max |e| -> (w h)^2/4
//     (Hairer, Lubich & Wanner, GNI I.1 and IX.8 for the modified energy).
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/metrics/energy_trace.h"
#include "problems/registry.h"

namespace solverlab {
namespace {

constexpr double w = 2, h = 0.01, T = 20;  // 2000 steps, w h = 0.02

EnergyTrace harmonic_trace(const std::string& solver, double dt = h, double t_end = T) {
  auto p = make_problem("harmonic", {"omega=2"});
  return trace_energy(*p, solver, dt, t_end, 200);
}

TEST(EnergyExperiment, EulerGainsExactlyOnePlusW2H2PerStep) {
  const EnergyTrace tr = harmonic_trace("euler");
  ASSERT_FALSE(tr.run.failed);
  for (const auto& s : tr.samples) {
    const double theory = std::pow(1 + w * w * h * h, double(s.step)) - 1;
    EXPECT_NEAR(s.energy_error, theory, 1e-11 * (1 + theory)) << "step " << s.step;
  }
  EXPECT_EQ(tr.samples.back().step, 2000);
  EXPECT_EQ(classify_drift(tr.energy, tr.run.failed), Drift::gain);
  EXPECT_GT(tr.energy.slope(), 0);
}

TEST(EnergyExperiment, ImplicitEulerLosesExactlyOnePlusW2H2PerStep) {
  const EnergyTrace tr = harmonic_trace("implicit-euler");
  ASSERT_FALSE(tr.run.failed);
  // Newton solves the linear step to its tolerance, not exactly: 1e-9 relative.
  for (const auto& s : tr.samples)
    EXPECT_NEAR(s.energy_error, std::pow(1 + w * w * h * h, -double(s.step)) - 1, 1e-9);
  EXPECT_EQ(classify_drift(tr.energy, tr.run.failed), Drift::loss);
}

TEST(EnergyExperiment, VelocityVerletIsBoundedByAQuarterOfWH2) {
  const EnergyTrace tr = harmonic_trace("velocity-verlet");
  const double bound = w * h * w * h / 4;
  for (const auto& s : tr.samples) {
    EXPECT_LE(s.energy_error, 1e-15);
    EXPECT_GE(s.energy_error, -bound * (1 + 1e-12));
    EXPECT_LE(s.energy_envelope, bound * (1 + 1e-12));
  }
  // x_n passes within w h of 0 every half period, where |e| = (w h)^2 (1 - x_n^2)/4.
  EXPECT_NEAR(tr.energy.max_abs, bound, bound * (w * h) * (w * h));
  EXPECT_EQ(classify_drift(tr.energy, tr.run.failed), Drift::bounded);
}

// Euler at w h = 2 multiplies E by 5 a step: e_k = 5^k - 1 passes the 1e6 blow-up threshold
// at k = 9 (5^9 = 1953125): the run stops there and its curve ends at step 8.
TEST(EnergyExperiment, ABlowUpEndsTheCurveAndIsFailed) {
  const EnergyTrace tr = harmonic_trace("euler", 1.0, 100);
  ASSERT_TRUE(tr.run.failed);
  EXPECT_DOUBLE_EQ(tr.run.failure_time, 9);
  EXPECT_EQ(tr.samples.back().step, 8);
  EXPECT_NEAR(tr.samples.back().energy_error, std::pow(5.0, 8) - 1, 1e-6);
  EXPECT_EQ(classify_drift(tr.energy, tr.run.failed), Drift::failed);
}

// The decision itself on signals whose answer is known by construction.
ErrorTrend trend_of(double (*e)(double)) {
  ErrorTrend t;
  t.t_half = 50;
  for (int i = 0; i <= 1000; ++i) t.add(0.1 * i, e(0.1 * i));
  return t;
}

TEST(EnergyExperiment, ClassifiesKnownSignals) {
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-6 * t; }), false), Drift::gain);
  EXPECT_EQ(classify_drift(trend_of([](double t) { return -1e-6 * t; }), false), Drift::loss);
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-3 * std::sin(t); }), false), Drift::bounded);
  // A fixed oscillation with a slow drift that doubles its envelope is not bounded.
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-3 * std::sin(t) - 3e-5 * t; }), false),
            Drift::loss);
  // sqrt(t) growth (a random walk's envelope) grows by sqrt 2 < 1.5: bounded.
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-8 * std::sqrt(t); }), false), Drift::bounded);
  // Round-off: growth below 1e-12 does not count.
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-15 * t; }), false), Drift::bounded);
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-6 * t; }), true), Drift::failed);
}

TEST(EnergyExperiment, LogSpacedStepsCoverTheRun) {
  const auto steps = log_spaced_steps(400000, 500);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), 1);
  EXPECT_EQ(steps.back(), 400000);
  EXPECT_LE(steps.size(), 500u);
  EXPECT_GT(steps.size(), 300u);
  for (size_t i = 1; i < steps.size(); ++i) EXPECT_GT(steps[i], steps[i - 1]);
  EXPECT_EQ(log_spaced_steps(1, 500), std::vector<long>{1});
}

}  // namespace
}  // namespace solverlab
