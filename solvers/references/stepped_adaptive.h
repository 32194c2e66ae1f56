// The loop every adaptive reference shares: the library takes accepted steps, the loop
// hits the output times (dense output, or steps clipped to each output time), caps the
// number of steps (option max_steps, so nothing can hang), turns every library failure
// into an AdaptiveOutcome failure, and handles constraints generically against the
// Problem interface: after a step that ends past a boundary (boundary_distance < 0) it
// bisects for the crossing time -- on the dense output when there is one (the odeint
// pattern of docs/library-traps.md, "No event location"), else by re-integrating from the last
// good point; not at all when the library stopped at a root it located itself (CVODE) --
// applies do_constraints there and restarts the library (its history, FSAL derivative or
// Nordsieck vector is stale: docs/library-traps.md).
#pragma once

#include <string>

#include "solvers/adaptive_solver.h"

namespace solverlab {

// tolerance_options() plus max_steps (the step budget of one integrate call).
Parameters adaptive_options(double default_tolerance = 1e-8);
// adaptive_options() plus the df/dt choice of the solvers that take a Jacobian.
Parameters jacobian_adaptive_options(double default_tolerance = 1e-8);

class SteppedAdaptive : public AdaptiveSolver {
 public:
  AdaptiveOutcome integrate(System& sys, double t0, State& s, double t_end,
                            const std::vector<double>& output_times,
                            const AdaptiveObserver& observe) final;

 protected:
  // Binds the library to `sys` (once per integrate call).
  virtual void begin(System& sys) = 0;
  // (Re)starts at (t, s), clearing every history: at t0 and after each bounce.
  virtual void restart(double t, const State& s) = 0;
  // Accepted steps from (t, s) towards t_limit: exactly one when one_step, else until
  // t == t_limit. Never past t_limit, except with dense output (one free step). Returns
  // "" or why it failed, with (t, s) at the last successful step.
  virtual std::string advance(double t_limit, bool one_step, double& t, State& s, long& accepted,
                              long& rejected) = 0;
  virtual bool has_dense_output() const { return false; }
  // The state at tau inside the last step (dense output only).
  virtual void dense_state(double, State&) {}
  // The last advance stopped at a boundary crossing the library located itself (CVODE's
  // root-finding): the loop bounces there instead of bisecting.
  virtual bool stopped_at_root() const { return false; }

 private:
  // State at tau in (t_prev, t]: dense output, or re-integration from (t_prev, s_prev).
  std::string state_at(double tau, double t_prev, const State& s_prev, State& out);
};

}  // namespace solverlab
