// How the suite runs forced-oscillator (problems/forced_oscillator.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses forced_oscillator_uses() {
  return {"forced-oscillator",
          {{.scene_class = SceneClass::smooth,
            .purpose = "A time-dependent force with an exact solution: a stage evaluated at the wrong "
                       "time shows in its order.",
            .convergence = StepSweep{.horizon = {.time = 10}, .dt_min = 1e-3, .dt_max = 0.2},
            .work_precision = StepSweep{.horizon = {.time = 10}, .dt_min = 1e-3, .dt_max = 0.2},
            // About 30 steps a natural period (2 pi/omega): the forced rosette, and Euler leaving it.
            // Not at equal scale: v spans twice x here, and square panels would crowd the x tics.
            .portrait = Portrait{.a = "x", .b = "v", .a_label = "position x", .b_label = "velocity v",
                                 .dt = {.time = 0.2}, .quick = {.time = 20}, .full = {.time = 20}}}}};
}

}  // namespace solverlab
