// The course's 'hacky' energy fix (notes, "Physics, Notation, and Calculus"): after each
// step "scale all velocities to keep E_tot constant, or limit its growth". For an energy
// E(q, v) = PE(q) + KE(v) with KE quadratic in v, scaling v by s gives PE + s^2 KE, so
// s = sqrt((E0 - PE(q)) / KE): E = E0 exactly. When PE(q) alone is at least E0 (or KE = 0)
// no scaling reaches E0; v = 0 then limits the growth to PE(q) - E0. Used by the claim
// smaller-steps-fix-blowups; unit-tested in tests/claims_velocity_scaling_test.cpp.
#pragma once

#include <string>

#include "problems/problem.h"

namespace solverlab {

// Scales the velocities of a mechanical state s = [q; v] in place as above.
void scale_velocities_to_energy(const Problem& problem, State& s, double e0);

struct ScaledRun {
  bool failed = false;
  double max_abs_rel_energy = 0;  // max_t |E - E0| / E_scale over every step
  double error = 0;               // global error at t_end against the exact solution, max norm
  State final_state;
};
// The solver stepped from the problem's initial state to t_end (a whole number of steps
// of dt), its velocities scaled after every step. The problem needs an energy and an
// exact solution.
ScaledRun velocity_scaled_run(const Problem& problem, const std::string& solver, double dt, double t_end);

}  // namespace solverlab
