// The course's 'hacky' energy fix (notes, "Physics, Notation, and Calculus"): after each
// step "scale all velocities to keep E_tot constant, or limit its growth". For an energy
// E(q, v) = PE(q) + KE(v) with KE quadratic in v, scaling v by s gives PE + s^2 KE, so
// s = sqrt((E_target - PE(q)) / KE) reaches E_target exactly. When PE(q) alone is at least
// E_target (or KE = 0) no scaling reaches it; v = 0 then keeps E as low as scaling can, at
// PE(q). Both readings of the slide: keep_constant scales to E0 after every step (up or
// down); limit_growth leaves the step alone until E exceeds E0 + allowance |E0| and then
// scales down to that cap. Used by the claims smaller-steps-fix-blowups,
// velocity-scaling-keeps-energy and velocity-scaling-limits-growth; unit-tested in
// tests/claims_velocity_scaling_test.cpp.
#pragma once

#include <string>
#include <vector>

#include "experiments/claims/claim.h"
#include "problems/problem.h"

namespace solverlab {

// Scales the velocities of a mechanical state s = [q; v] in place as above, towards the
// energy `target`. Returns false when no scaling reaches it (v was set to 0).
bool scale_velocities_to_energy(const Problem& problem, State& s, double target);

enum class EnergyRule { keep_constant, limit_growth };
struct VelocityScaling {
  EnergyRule rule = EnergyRule::keep_constant;
  double allowance = 0;  // limit_growth: the cap is E0 + allowance |E0|
};

struct ScaledRun {
  bool failed = false;
  double max_abs_rel_energy = 0;  // max_t |E - E0| / E_scale over every step
  double max_rel_gain = 0;        // max_t (E - E0) / E_scale over every step
  double error = 0;               // global error at t_end against the exact solution, max norm
  double first_stall = -1;        // the first time no scaling reached the target (v set to 0); -1: never
  bool frozen_at_end = false;     // every velocity is 0 at t_end: the motion has stopped
  State final_state;
};
// The solver stepped from the problem's initial state to t_end (a whole number of steps
// of dt), its velocities scaled after every step by `scaling`. The problem needs an
// energy and an exact solution.
ScaledRun velocity_scaled_run(const Problem& problem, const std::string& solver, double dt, double t_end,
                              VelocityScaling scaling = {});

// The sweep of the two velocity-scaling claims: the oscillator (omega = 1) from three
// starts, at step sizes where plain Euler blows up, over T = kScalingHorizon.
struct OscillatorStart {
  std::string name;
  double x0, v0;
};
const std::vector<OscillatorStart>& scaling_starts();  // rest, moving, between (phase pi/4)
std::string scaling_starts_text();                      // "rest (x0=1, v0=0), ..." for statements
constexpr double kScalingHorizon = 50;
const std::vector<double>& scaling_dts();               // omega dt from 0.02 to 0.2
// Plain Euler "blows up" at a dt when its energy at T is at least this multiple of E0.
constexpr double kBlowUpFactor = 2;

// One case: plain `solver`'s energy factor E(T)/E0 and the scaled run from `start` at dt.
struct ScalingCase {
  double plain_factor = 0;  // E(T)/E0 of the unscaled run (NaN when it failed)
  ScaledRun scaled;
};
ScalingCase scaling_case(const OscillatorStart& start, const std::string& solver, double dt, VelocityScaling scaling);

// The slide's assertion on one case, "the fix stops the blow-up": NOT DECIDED when plain
// euler did not blow up there (E(T) < kBlowUpFactor E0: outside the slide's scope) or a
// run failed; CONFIRMED when the scaled run's energy stayed within `bound` at every step
// (keep_constant: |E - E0|/E0 <= bound; limit_growth: (E - E0)/E0 <= bound); REFUTED else.
Verdict scaling_case_verdict(const ScalingCase& c, EnergyRule rule, double bound);

// Both claims' decision over scaling_starts() x scaling_dts() with `solver` (asked for
// through ctx): the cases above, combined; beyond the slide, whether the motion goes on
// (the velocities are not all zero at T) in every case.
Observation decide_velocity_scaling(const ClaimContext& ctx, VelocityScaling scaling, double bound);

}  // namespace solverlab
