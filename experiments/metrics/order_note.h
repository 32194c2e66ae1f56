// Observed against declared order: the flag and its one-line reason for the tables
// (convergence CSV, report summary). Flagged when |observed - declared| > order_tolerance,
// the order check's tolerance; the reason names the first effect the data shows:
//   - pre-asymptotic range: the slope over the two finest steps of the window is nearer
//     the declared order than the fit, by more than the tolerance (the errors are still
//     turning toward the declared order: rope-chain's symplectic-euler, whose O(dt^2)
//     term dominates until dt ~ 1e-4);
//   - full-period cancellation: T is a whole number of the problem's periods, over which
//     the leading error term can cancel (kepler's one orbit: symplectic Euler is Verlet
//     conjugated by a half kick, and over a closed orbit the two half kicks cancel);
//   - a window of only 2 points;
//   - else: no cause found by these checks.
#pragma once

#include <string>

#include "experiments/metrics/convergence.h"

namespace solverlab {

inline constexpr double order_tolerance = 0.15;  // as OrderCheck::tolerance

// Empty when the orders agree or no order was fitted; else
// "declared 1, observed 1.99: full-period cancellation (T is 1 whole period ...)".
std::string order_note(const Convergence& c);

}  // namespace solverlab
