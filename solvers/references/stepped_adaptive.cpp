#include "solvers/references/stepped_adaptive.h"
#include "support/format.h"

#include <cmath>

namespace solverlab {

Parameters adaptive_options(double default_tolerance) {
  Parameters p = tolerance_options(default_tolerance);
  p.integer("max_steps", 100000000, 1, 1000000000000L,
            "accepted-step budget of a run; exceeding it is a failure");
  return p;
}

Parameters jacobian_adaptive_options(double default_tolerance) {
  Parameters p = adaptive_options(default_tolerance);
  p.flag("autonomous", false,
         "true: take df/dt = 0 (no evaluations); false: forward difference in t "
         "(2 counted f evaluations per Jacobian)");
  return p;
}

std::string SteppedAdaptive::state_at(double tau, double t_prev, const State& s_prev, State& out) {
  if (has_dense_output()) {
    dense_state(tau, out);
    return "";
  }
  restart(t_prev, s_prev);
  out = s_prev;
  double t = t_prev;
  long accepted = 0, rejected = 0;  // re-integration work shows in the f count only
  return advance(tau, false, t, out, accepted, rejected);
}

AdaptiveOutcome SteppedAdaptive::integrate(System& sys, double t0, State& s, double t_end,
                                           const std::vector<double>& output_times,
                                           const AdaptiveObserver& observe) {
  const Problem& problem = sys.problem();
  const bool constrained = problem.has_constraints();
  const bool dense = has_dense_output();
  const bool per_step = output_times.empty() || constrained;
  const long max_steps = options().get_integer("max_steps");
  AdaptiveOutcome out;
  auto fail = [&](const std::string& why) {
    out.ok = false;
    out.failure = name() + ": " + why;
  };
  begin(sys);
  restart(t0, s);
  double t = t0;
  size_t next = 0;  // the next output time
  State s_prev, probe;
  while (t < t_end) {
    if (out.accepted_steps >= max_steps) {
      fail("step budget max_steps=" + std::to_string(max_steps) + " exhausted at t=" +
           format_number(t));
      break;
    }
    const double t_prev = t;
    s_prev = s;
    const double limit = (dense || output_times.empty()) ? t_end : output_times[next];
    const std::string why =
        advance(limit, per_step || dense, t, s, out.accepted_steps, out.rejected_steps);
    if (!why.empty() || !s.allFinite()) {
      if (why.empty()) t = t_prev, s = s_prev;
      fail(why.empty() ? "non-finite state after the step from t=" + format_number(t_prev) : why);
      break;
    }
    if (constrained && problem.boundary_distance(s) < 0) {
      // Bisect for the crossing; keep the state just past it, where do_constraints acts.
      double inside = t_prev, outside = t;
      std::string err;
      if (stopped_at_root()) inside = outside, probe = s;  // located to the library's tolerance
      for (int i = 0; i < 200 && err.empty() &&
                      outside - inside > 1e-14 * std::max(1.0, std::abs(outside));
           ++i) {
        const double mid = 0.5 * (inside + outside);
        err = state_at(mid, t_prev, s_prev, probe);
        (problem.boundary_distance(probe) < 0 ? outside : inside) = mid;
      }
      if (err.empty() && inside < outside) err = state_at(outside, t_prev, s_prev, probe);
      if (!err.empty()) {
        t = t_prev, s = s_prev;
        fail("locating a contact: " + err);
        break;
      }
      for (; dense && next < output_times.size() && output_times[next] < outside; ++next) {
        dense_state(output_times[next], s);
        observe(output_times[next], s);
      }
      t = outside;
      s = probe;
      problem.do_constraints(t, s, &out.contacts);
      restart(t, s);
      if (output_times.empty()) observe(t, s);
      continue;
    }
    if (constrained && problem.do_constraints(t, s, &out.contacts)) restart(t, s);
    if (output_times.empty()) {
      if (t > t_end) dense_state(t_end, s), t = t_end;
      observe(t, s);
    } else if (dense) {
      for (; next < output_times.size() && output_times[next] <= t; ++next) {
        dense_state(output_times[next], probe);
        observe(output_times[next], probe);
      }
    } else if (next < output_times.size() && t >= output_times[next]) {
      observe(output_times[next++], s);
    }
  }
  if (out.ok && t > t_end) dense_state(t_end, s), t = t_end;
  out.t_reached = t;
  return out;
}

}  // namespace solverlab
