// Adaptive (tolerance-controlled) references -- odeint's dopri5, rkf78, bulirsch-stoer,
// rosenbrock4 and GSL's rkf45, rk8pd, msadams, msbdf, bsimp -- integrate whole
// intervals with their own step control instead of taking the fixed steps the course's
// solvers take. They are registered, named and given options (rtol, atol) exactly like
// every other solver; the simulation loop calls integrate() instead of step().
#pragma once

#include <functional>
#include <vector>

#include "solvers/solver.h"

namespace solverlab {

struct AdaptiveOutcome {
  bool ok = true;
  std::string failure;  // the library's reason (GSL error code, odeint exception)
  double t_reached = 0;
  long accepted_steps = 0;
  long rejected_steps = 0;
  std::vector<ContactEvent> contacts;  // constrained problems: each bounce made
};

// Called at each output time (or after each accepted step when there are none).
using AdaptiveObserver = std::function<void(double t, const State& s)>;

class AdaptiveSolver : public Solver {
 public:
  bool is_adaptive() const final { return true; }
  void reset(System&, double, const State&, double) final {}
  StepResult step(System&, double, const State&, double, State&) final {
    return StepResult::fail(name() + " is adaptive: it integrates intervals, not fixed steps");
  }
  // Advances s in place from t0 to t_end. `output_times` (increasing, in (t0, t_end],
  // ending at t_end) are where observe() is called; empty means after every accepted
  // step. Never throws for numerical trouble: a failure is returned with s and
  // t_reached at the last successful step.
  virtual AdaptiveOutcome integrate(System& sys, double t0, State& s, double t_end,
                                    const std::vector<double>& output_times,
                                    const AdaptiveObserver& observe) = 0;
};

// rtol and atol, the options every adaptive reference takes.
Parameters tolerance_options(double default_tolerance = 1e-8);

}  // namespace solverlab
