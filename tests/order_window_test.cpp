// The order fit's window (experiments/metrics/order_window.h) on made-up error columns
// whose order is known by construction: C h^p, with points replaced by round-off noise.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/metrics/order_window.h"

namespace solverlab {
namespace {

// Ten steps from 0.05 down by halves, a kepler-like horizon (one orbit, T = 2 pi) and
// state size 2: errors C h^4 run from 6e-6 to 1e-16, so the finest ones are noise.
OrderWindowInput fourth_order(double c) {
  OrderWindowInput in;
  in.declared_order = 4;
  in.t_end = 2 * M_PI;
  in.state_scale = 2;
  for (int k = 0; k < 10; ++k) {
    in.dts.push_back(0.05 * std::pow(0.5, k));
    in.errors.push_back(c * std::pow(in.dts.back(), 4));
  }
  return in;
}

TEST(OrderWindow, IdenticalErrorsGiveIdenticalWindowsAndOrders) {
  const OrderWindow a = order_window(fourth_order(1)), b = order_window(fourth_order(1));
  ASSERT_TRUE(a.order && b.order);
  EXPECT_EQ(*a.order, *b.order);
  EXPECT_EQ(a.in_window, b.in_window);
  EXPECT_NEAR(*a.order, 4, 1e-9);
}

// rk4 and odeint-rk4 are one algorithm: their errors agree above ~1e-11 and differ in
// the round-off noise below it (kepler: 8.9e-13 against 2.4e-13 at dt = 2e-4).
TEST(OrderWindow, ErrorsThatDifferOnlyBelow1e12GiveTheSameOrder) {
  OrderWindowInput a = fourth_order(1), b = fourth_order(1);
  const double noise_a[] = {8.9e-13, 7.1e-13, 9.0e-13, 6.0e-13};
  const double noise_b[] = {2.4e-13, 5.0e-13, 3.0e-13, 4.4e-13};
  int replaced = 0;
  for (size_t i = 0; i < a.errors.size(); ++i)
    if (a.errors[i] < 1e-12) a.errors[i] = noise_a[replaced % 4], b.errors[i] = noise_b[replaced++ % 4];
  ASSERT_GE(replaced, 3);
  const OrderWindow wa = order_window(a), wb = order_window(b);
  ASSERT_TRUE(wa.order && wb.order);
  EXPECT_EQ(wa.in_window, wb.in_window);
  EXPECT_NEAR(*wa.order, *wb.order, 1e-12);
  EXPECT_NEAR(*wa.order, 4, 0.01);
}

// odeint-mclachlan4 on harmonic (T = 10, state size 1): 1.8e-15 at dt = 1e-3, where
// 1e4 steps of rounding (2e-12) hide any truncation error.
TEST(OrderWindow, APointAtTheRoundOffFloorIsLeftOut) {
  OrderWindowInput in;
  in.declared_order = 4;
  in.t_end = 10;
  for (int i = 0; i < 10; ++i) {
    in.dts.push_back(0.2 * std::pow(1e-3 / 0.2, i / 9.0));
    in.errors.push_back(1.3e-3 * std::pow(in.dts.back(), 4));
  }
  in.errors.back() = 1.8e-15;
  const OrderWindow w = order_window(in);
  ASSERT_TRUE(w.order);
  EXPECT_FALSE(w.in_window.back());
  EXPECT_TRUE(w.in_window.front());
  EXPECT_NEAR(*w.order, 4, 0.01);
}

// A point within 100x the truth's error bar measures the truth, not the solver.
TEST(OrderWindow, APointAtTheTruthFloorIsLeftOut) {
  OrderWindowInput in = fourth_order(1e4);
  in.t_end = 1e-3;  // no round-off in sight: only the truth's bar limits
  in.reference_error_bar = 1e-11;
  in.errors[6] = 5e-10;  // the truth's own error: 50 bars
  const OrderWindow w = order_window(in);
  ASSERT_TRUE(w.order);
  EXPECT_TRUE(w.in_window[5]);
  for (size_t i = 6; i < w.in_window.size(); ++i) EXPECT_FALSE(w.in_window[i]) << i;
  EXPECT_NEAR(*w.order, 4, 1e-9);
}

}  // namespace
}  // namespace solverlab
