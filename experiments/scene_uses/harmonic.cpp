// How the suite runs harmonic (problems/harmonic.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses harmonic_uses() {
  return {"harmonic",
          {{.scene_class = SceneClass::smooth,
            .purpose = "The simplest oscillator, with an exact solution: orders, costs and stability "
                       "limits read as omega dt.",
            // Errors from ~1e-1 (euler at 0.2) down to round-off (rk4 at 1e-3) over T = 10.
            .convergence = StepSweep{.horizon = {.time = 10}, .dt_min = 1e-3, .dt_max = 0.2},
            .work_precision = StepSweep{.horizon = {.time = 10}, .dt_min = 1e-3, .dt_max = 0.2},
            // 20 steps a period: every step is seen, and Euler's spiral leaves the circle.
            .portrait = Portrait{.a = "x", .b = "v", .a_label = "position x", .b_label = "velocity v",
                                 .dt = {.per_period = 20}, .quick = {.periods = 4}, .full = {.periods = 4},
                                 .equal_scale = true, .points = true},
            .stability = StabilitySweep{.full = {{}}},
            // From rest position Verlet's motionless start costs an order; moving, all of it. At
            // dt = 0.02 over T = 50 the start's h/2 offset is 12x the phase error both starts share.
            .verlet_start = StartStudy{.variants = {{"rest", {"v0=0"}}, {"moving", {"v0=1"}}},
                                       .dt = {.time = 0.02}, .trace = {.time = 50}, .converge = {.time = 10},
                                       .dt_min = 1e-3, .dt_max = 0.1},
            .iterations = IterationStudy{.horizon = {.time = 10}, .dts = {0.1, 0.03, 0.01}},
            // rk4's truncation T dt^4/120 meets the random walk of rounding eps sqrt(T/dt) near
            // dt ~ 5e-4 (experiments/metrics/round_off.h), rk3's T dt^3/24 near 4e-5; order-2
            // solvers' near 1e-6 would need 1e9 steps to show the rise.
            .round_off = RoundOffStudy{.solvers = {"rk4", "rk3"}, .horizon = {.periods = 1},
                                       .dt_max = 0.3, .dt_min = 1e-7, .dt_min_quick = 1e-6}}}};
}

}  // namespace solverlab
