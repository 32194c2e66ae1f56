// Shared by the two Verlet bounce claims: bouncing-ball runs (height 1 m, vx0 = 0.7 m/s,
// walls at +-1 m) over T = 1.5 s for a range of step sizes, restitutions and both contact
// modes, with the figures that say whether the bounces worked, each against the exact
// solution (t0 = sqrt(2h/g)): the apex after the first floor impact against e^2 h, the
// first two impact times against t0 and t0 (1 + 2e), and vx after the wall at x = 1 m
// (t = 1.43 s) against -e vx0.
// contact=course repairs the state after the step (reflecting the overshoot scaled by
// e); contact=event bisects the step and bounces at the crossing. What differs between
// the two at the same dt belongs to the contact repair, not to the integrator.
#pragma once

#include <cmath>

#include "experiments/claims/claim_helpers.h"

namespace solverlab {

const std::vector<double> kBounceDts = {1e-3, 2e-3, 5e-3, 1e-2, 1.0 / 60};
const std::vector<double> kBounceRestitutions = {0.8, 0.5};
constexpr double kBounceT = 1.5;

struct BounceFigures {
  double apex_ratio;    // apex after the first impact / (e^2 h)
  double time_error;    // the larger error of the first two impact times, / t0 (1 if missing)
  double vx_ratio;      // vx(T) / (-e vx0)
  // How far the course's repair after the step can raise the apex, relative (derived in
  // velocity_verlet_bounces.cpp): dt sqrt(2 g/h) (1 + 1/e).
  double repair_bound;
  BounceRecord record;
};

inline std::vector<std::string> bounce_settings(double e, const std::string& contact) {
  return {"restitution=" + num(e), "contact=" + contact};
}

inline BounceFigures bounce_figures(const std::string& solver, double dt, double e, const std::string& contact) {
  auto p = make_problem("bouncing-ball", bounce_settings(e, contact));
  const double h = p->parameters().get("height"), vx0 = p->parameters().get("vx0");
  const double t0 = std::sqrt(2 * h / p->parameters().get("gravity"));
  BounceFigures f;
  f.record = bounce_record(*p, solver, dt, kBounceT, std::max(1L, std::lround(1e-2 / dt)));
  f.apex_ratio = f.record.apex_after_first / (e * e * h);
  f.repair_bound = dt * std::sqrt(2 * p->parameters().get("gravity") / h) * (1 + 1 / e);
  const auto& ct = f.record.contact_times;
  f.time_error = ct.size() < 2 ? 1 : std::max(std::abs(ct[0] - t0), std::abs(ct[1] - t0 * (1 + 2 * e))) / t0;
  auto s = make_solver(solver);
  const double steps = std::round(kBounceT / dt);
  f.vx_ratio = simulate(*p, *s, RunOptions{kBounceT / steps, kBounceT}).final_state[2] / (-e * vx0);
  return f;
}

}  // namespace solverlab
