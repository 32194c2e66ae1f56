// The energy experiment's measurement (trace_energy) and decision (classify_drift) against
// what theory says on the harmonic oscillator x'' = -w^2 x, E = v^2/2 + w^2 x^2/2:
//   euler:          E_{n+1} = (1 + w^2 h^2) E_n exactly        -> e_n = (1 + w^2 h^2)^n - 1, GAIN
//   implicit-euler: E_{n+1} = E_n / (1 + w^2 h^2) exactly      -> e_n = (1 + w^2 h^2)^-n - 1, LOSS
//   velocity-verlet conserves v^2/2 + w^2 x^2 (1 - w^2 h^2/4)/2 exactly, so from x0 = 1, v0 = 0
//     e_n = -(w h)^2 (1 - x_n^2)/4 in [-(w h)^2/4, 0]: BOUNDED, max |e| -> (w h)^2/4
//     (Hairer, Lubich & Wanner, GNI I.1 and IX.8 for the modified energy).
#include <gtest/gtest.h>

#include "support/format.h"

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
  // A fixed oscillation with a drift that moves it by 3x its amplitude over T = 100 is not bounded.
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-3 * std::sin(t) - 3e-5 * t; }), false),
            Drift::loss);
  // Round-off: growth below 1e-10 does not count.
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-15 * t; }), false), Drift::bounded);
  EXPECT_EQ(classify_drift(trend_of([](double t) { return 1e-6 * t; }), true), Drift::failed);
}

// The fitted secular drift b T against the oscillation amplitude a, on
// e(t) = a sin(w t) + b t over T = 100 (w = 1: ~16 periods). The rule flips at b T = a
// (bounded_drift_ratio = 1): b T = 10 a must be GAIN (or LOSS for -b), b T = a/10 BOUNDED.
ErrorTrend oscillation_with_drift(double a, double b) {
  ErrorTrend t;
  for (int i = 0; i <= 10000; ++i) t.add(0.01 * i, a * std::sin(0.01 * i) + b * 0.01 * i);
  return t;
}

TEST(EnergyExperiment, DriftAgainstOscillationDecidesTheClass) {
  const double a = 1e-3, T = 100;
  EXPECT_EQ(classify_drift(oscillation_with_drift(a, 0), false), Drift::bounded);
  EXPECT_EQ(classify_drift(oscillation_with_drift(a, 10 * a / T), false), Drift::gain);
  EXPECT_EQ(classify_drift(oscillation_with_drift(a, -10 * a / T), false), Drift::loss);
  EXPECT_EQ(classify_drift(oscillation_with_drift(a, 0.1 * a / T), false), Drift::bounded);
  // The measures themselves: b T recovered from the fit, the amplitude of a sinusoid about it.
  const ErrorTrend t = oscillation_with_drift(a, 10 * a / T);
  // a sin(w t) alone fits b = 12/T^3 int (t - T/2) a sin(w t) dt, at most 12 a/(w T^2) in size:
  // b T is off by up to 12 a/(w T) = 0.12 a.
  EXPECT_NEAR(t.secular_change(), 10 * a, 12 * a / T);
  EXPECT_NEAR(t.oscillation(), a, 0.05 * a);
}

// The AB2 case of kepler: a linear growth from 3e-3 to 8e-2 with an early transient of 0.1 x
// larger than anything in the first half after it: the halves' maxima called it BOUNDED
// (first-half max set by the transient); the fitted drift does not.
TEST(EnergyExperiment, ALinearGrowthAfterALargeTransientIsNotBounded) {
  ErrorTrend t;
  t.t_half = 50;
  for (int i = 0; i <= 10000; ++i) {
    const double time = 0.01 * i;
    const double transient = time < 1 ? 0.09 * std::sin(M_PI * time) : 0;  // 0.09 > every later value
    t.add(time, 3e-3 + 7.7e-4 * time + 1e-3 * std::sin(5 * time) + transient);
  }
  ASSERT_GT(t.first_half_max, t.second_half_max / 1.5);  // what the old rule saw: "bounded"
  EXPECT_EQ(classify_drift(t, false), Drift::gain);
}

TEST(EnergyExperiment, TheRuleInCaptionsCarriesTheConstants) {
  const std::string rule = drift_rule();
  for (double c : {bounded_drift_ratio, lost_level, roundoff_level})
    EXPECT_NE(rule.find(format_number(c)), std::string::npos) << format_number(c) << " in " << rule;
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
