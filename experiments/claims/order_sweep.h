// The range every order claim speaks of (decided over the range, at least 6 cases, so that one scene cannot carry it):
// six smooth mechanical scenes -- the oscillator from two starting phases, the driven
// oscillator (time-dependent: a stage taken at the wrong time loses the order), kepler at
// two eccentricities over one orbit, and the nonlinear spring pendulum -- each swept over
// ten or twelve step sizes wide enough that methods of order 1 to 4 all reach their asymptotic
// window before round-off (converge() finds the window; measured 2026-12-16: euler 1.00
// to 1.02, rk4 3.99 to 4.07 on these six). One fitted order per scene is one case.
#pragma once

#include <string>
#include <vector>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

struct OrderScene {
  std::string label;                  // e.g. "kepler e=0.6", the case's settings
  std::string problem;
  std::vector<std::string> settings;  // --set NAME=VALUE
  double dt_lo = 0, dt_hi = 0, t_end = 0;
  int points = 10;                    // log-spaced steps from dt_hi down to dt_lo
};

const std::vector<OrderScene>& order_scenes();
// The sweep the claims' figures draw (one scene keeps a figure readable), and how a caption
// names it: "kepler e=0.6 (one of the 6 scenes decided)".
const OrderScene& plotted_order_scene();
std::string plotted_order_scene_text();
// "harmonic (T=10, 10 dt in 1e-04..0.2), ..." for statements, generated from order_scenes().
std::string order_scenes_text();

// An interval of orders a claim accepts, e.g. [1.8, 2.2].
struct OrderRange {
  double lo = 0, hi = 0;
  bool has(double order) const { return order >= lo && order <= hi; }
  std::string text() const { return "[" + num(lo) + ", " + num(hi) + "]"; }
};

// The fitted order of `solver` on one scene (NaN when no asymptotic window was found).
OrderFit scene_order(const OrderScene& scene, const std::string& solver);

// One case per scene: `solver`'s fitted order, CONFIRMED inside `window`, REFUTED outside
// (a failed fit is outside). Adds the evidence, and the plotted scene's sweep as a series
// named `series` ("" draws none). The solver is asked for through ctx (counterexamples replace it).
void add_order_cases(Observation& o, const ClaimContext& ctx, const std::string& solver,
                     OrderRange window, const std::string& series);

}  // namespace solverlab
