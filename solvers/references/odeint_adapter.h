// Glue between the harness's System and Boost.Odeint. odeint copies systems, steppers and
// observers by value (docs/library-traps.md, "Systems, steppers and observers are copied"), so the wrappers
// hold a pointer to the System, whose counters are the only ones (the library counts
// nothing), and are passed with std::ref anyway so that their buffers are not copied.
#pragma once

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <string>
#include <utility>

#include "solvers/references/odeint_include.h"
#include "solvers/solver.h"
#include "support/format.h"

namespace solverlab::odeint_glue {

namespace odeint = boost::numeric::odeint;

// dx/dt = f(t, x): one counted f evaluation per call.
struct Derivative {
  System* sys = nullptr;
  void operator()(const State& x, State& dxdt, double t) const { sys->f(t, x, dxdt); }
};

// velocity_verlet's system acc(q, v, a, t): one counted acceleration per call.
struct Acceleration {
  System* sys = nullptr;
  void operator()(const State& q, const State& v, State& a, double t) const {
    sys->acceleration(t, q, v, a);
  }
};

// A fixed-step explicit odeint stepper driven by our own loop over do_step (never
// integrate_const, which drops the last step for large t1: docs/library-traps.md).
template <class Stepper>
class Explicit final : public Solver {
 public:
  void reset(System& sys, double, const State&, double) override {
    stepper_ = Stepper();
    f_.sys = &sys;
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    f_.sys = &sys;
    stepper_.do_step(std::ref(f_), s1, t, s2, h);
    return {};
  }

 private:
  Stepper stepper_;
  Derivative f_;
};

// One or more accepted steps of a controlled stepper (try_step on x in place) towards
// t_limit, never past it: the step is clipped so that output times are hit exactly.
// Gives up with a reason (never throws, never hangs) on step-size underflow or 500
// consecutive rejections (odeint's own failed_step_checker limit).
template <class Controlled, class Sys, class X>
std::string controlled_advance(Controlled& stepper, Sys& system, X& x, double& t, double& dt_next,
                               double t_limit, bool one_step, long& accepted, long& rejected) {
  try {
    for (;;) {
      const bool clipped = dt_next >= t_limit - t;
      double dt = clipped ? t_limit - t : dt_next;
      int fails = 0;
      for (;;) {
        if (!(dt > 1e-14 * std::max(1.0, std::abs(t))))
          return "step size underflow (dt=" + format_number(dt) + ") at t=" + format_number(t);
        if (stepper.try_step(std::ref(system), x, t, dt) == odeint::success) break;
        ++rejected;
        if (++fails >= 500) return "500 consecutive rejected steps at t=" + format_number(t);
      }
      ++accepted;
      if (clipped && fails == 0) {
        t = t_limit;  // t_old + (t_limit - t_old) need not round back to t_limit
        dt_next = std::max(dt_next, dt);
      } else {
        if (clipped && t >= t_limit - 1e-15 * std::abs(t_limit)) t = std::min(t, t_limit);
        dt_next = dt;
      }
      if (one_step || t >= t_limit) return "";
    }
  } catch (const std::exception& e) {
    return std::string("odeint: ") + e.what();
  }
}

}  // namespace solverlab::odeint_glue
