// Orders the convergence experiment fits on real solvers, against theory: the declared
// order, and one order for one algorithm whichever library implements it.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/metrics/convergence.h"

namespace solverlab {
namespace {

// The convergence experiment's kepler sweep (experiments/convergence_experiment.cpp):
// one orbit, ten steps from 2e-4 to 0.05.
Convergence kepler(const std::string& solver) {
  return converge({"kepler", {}, solver, parse_dt_range("2e-4:0.05:10"), 2 * M_PI});
}

// rk4 and odeint-rk4 are the same Butcher tableau: their errors agree to 1e-11. The order
// is 4 within the order check's 0.15: the coarsest steps are still pre-asymptotic on the
// e = 0.6 orbit (local slopes 4.4 falling to 4.02).
TEST(ConvergenceOrders, OneAlgorithmFitsOneOrder) {
  const Convergence a = kepler("rk4"), b = kepler("odeint-rk4");
  ASSERT_TRUE(a.order && b.order);
  EXPECT_NEAR(*a.order, *b.order, 0.01);
  EXPECT_NEAR(*a.order, 4, 0.15);
}

TEST(ConvergenceOrders, McLachlanFourOnKeplerIsFourthOrder) {
  const Convergence c = kepler("odeint-mclachlan4");
  ASSERT_TRUE(c.order);
  EXPECT_NEAR(*c.order, 4, 0.15);
}

// Harmonic T = 10: odeint-mclachlan4 reaches 1.8e-15 at dt = 1e-3, which is rounding.
TEST(ConvergenceOrders, NoPointBelowTheRoundOffFloorIsFitted) {
  const Convergence c = converge({"harmonic", {}, "odeint-mclachlan4", parse_dt_range("1e-3:0.2:10"), 10});
  ASSERT_TRUE(c.order && c.window_dt_min);
  for (size_t i = 0; i < c.dts.size(); ++i) {
    if (c.errors[i] < 1e-13) {
      EXPECT_LT(c.dts[i], *c.window_dt_min) << "dt " << c.dts[i];
    }
  }
  EXPECT_NEAR(*c.order, 4, 0.02);
}

}  // namespace
}  // namespace solverlab
