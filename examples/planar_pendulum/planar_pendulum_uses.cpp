// How the suite runs planar-pendulum (examples/planar_pendulum/planar_pendulum.cpp): a
// conservative scene is in the convergence, work-precision, energy and trajectories
// experiments (experiments/suite_use.h says what each declaration means).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses planar_pendulum_uses() {
  return {"planar-pendulum",
          {{.scene_class = SceneClass::conservative,
            .purpose = "A planar pendulum swinging to 1 rad: a nonlinear oscillator whose period grows with "
                       "its amplitude.",
            .convergence = StepSweep{.horizon = {.periods = 1}, .dt_min = 1e-3, .dt_max = 0.05},
            .work_precision = StepSweep{.horizon = {.periods = 5}, .dt_min = 1e-3, .dt_max = 0.05},
            .energy = LongRun{.dt = {.per_period = 100}, .quick = {.periods = 50}, .full = {.periods = 500}},
            .portrait = Portrait{.a = "theta", .b = "omega", .a_label = "angle theta (rad)",
                                 .b_label = "angular velocity omega (rad/s)", .dt = {.per_period = 25},
                                 .quick = {.periods = 4}, .full = {.periods = 4}, .points = true}}}};
}

}  // namespace solverlab
