// Shared by the two Verlet bounce claims: one bouncing-ball run (defaults: height 1 m,
// e = 0.8, vx0 = 0.7 m/s, walls at +-1 m, contact=course) at dt = 1e-3 over T = 1.5 s,
// with the figures that say whether the bounces worked: the apex after the first floor
// impact against the exact e^2 h = 0.64 m, the floor impacts against the exact 2 in
// [0, 1.5] s (t = 0.45 s and 1.17 s), and vx after the wall at x = 1 m (t = 1.43 s)
// against the exact -e vx0 = -0.56 m/s.
#pragma once

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

struct BounceFigures {
  double apex_ratio;   // apex after the first impact / (e^2 h)
  int floor_contacts;
  double vx_ratio;     // vx(T) / (-e vx0)
  BounceRecord record;
};

inline BounceFigures bounce_figures(const std::string& solver) {
  auto p = make_problem("bouncing-ball");
  const double e = p->parameters().get("restitution"), h = p->parameters().get("height");
  const double vx0 = p->parameters().get("vx0");
  BounceFigures f;
  f.record = bounce_record(*p, solver, 1e-3, 1.5, 10);
  f.apex_ratio = f.record.apex_after_first / (e * e * h);
  f.floor_contacts = f.record.floor_contacts;
  auto s = make_solver(solver);
  f.vx_ratio = simulate(*p, *s, RunOptions{1e-3, 1.5}).final_state[2] / (-e * vx0);
  return f;
}

}  // namespace solverlab
