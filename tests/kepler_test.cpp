// kepler: the exact solution against facts of the Kepler ellipse with a = 1 (Murray &
// Dermott 2.4-2.5): it returns to pericentre after T = 2 pi/sqrt(mu), reaches apocentre
// (-(1+e), 0) with speed sqrt(mu (1-e)/(1+e)) at T/2, and keeps E = -mu/2 and
// L = sqrt(mu (1 - e^2)) along the way.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "problems/registry.h"
#include "support/format.h"

namespace solverlab {
namespace {

class KeplerExact : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(KeplerExact, MatchesTheEllipse) {
  const auto [e, mu] = GetParam();
  auto p = make_problem("kepler", {"eccentricity=" + format_number(e), "mu=" + format_number(mu)});
  const double T = 2 * std::numbers::pi / std::sqrt(mu);
  const State s0 = p->initial_state();
  State s;
  p->exact(T, s);
  EXPECT_LE((s - s0).lpNorm<Eigen::Infinity>(), 1e-12 * (1 + s0.lpNorm<Eigen::Infinity>()));
  p->exact(T / 2, s);
  EXPECT_NEAR(s[0], -(1 + e), 1e-13);
  EXPECT_NEAR(s[1], 0, 1e-13);
  EXPECT_NEAR(s[2], 0, 1e-13);
  EXPECT_NEAR(s[3], -std::sqrt(mu * (1 - e) / (1 + e)), 1e-13);
  for (int i = 1; i < 200; ++i) {
    p->exact(T * i / 200.0 + 0.01 * i, s);
    EXPECT_NEAR(p->energy(s), -mu / 2, 1e-13 * (mu + 0.5 * s0[3] * s0[3]));
    EXPECT_NEAR(p->invariant(0, s), std::sqrt(mu * (1 - e * e)), 1e-13 * (1 + s0[3]));
  }
  // Long horizons: after 10^4 periods only the rounding of t = 10^4 T (~1e-12 relative
  // in the mean anomaly, times the pericentre speed) separates it from the start.
  p->exact(1e4 * T, s);
  EXPECT_LE((s - s0).lpNorm<Eigen::Infinity>(), 1e-10 * (1 + s0[3]) * (1 + s0[3]));
}

INSTANTIATE_TEST_SUITE_P(Eccentricities, KeplerExact,
                         ::testing::Combine(::testing::Values(0.0, 0.3, 0.6, 0.9, 0.99, 0.999),
                                            ::testing::Values(1.0, 4.0)));

TEST(Kepler, DeclaresItsInvariantsAndFrequency) {
  auto p = make_problem("kepler", {});
  EXPECT_EQ(p->invariant_names(), std::vector<std::string>{"angular_momentum"});
  EXPECT_TRUE(p->has_exact());
  EXPECT_FALSE(make_problem("kepler", {"softening=0.01"})->has_exact());
  // Radial tidal rate at pericentre sqrt(2 mu / r_p^3), r_p = 1 - e = 0.4.
  EXPECT_NEAR(p->highest_frequency(), std::sqrt(2 / (0.4 * 0.4 * 0.4)), 1e-12);
  const State s0 = p->initial_state();
  EXPECT_NEAR(s0[3], 2.0, 1e-15);  // sqrt((1 + 0.6)/(1 - 0.6))
}

}  // namespace
}  // namespace solverlab
