// How the suite runs arenstorf (problems/arenstorf.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses arenstorf_uses() {
  return {"arenstorf",
          {{.scene_class = SceneClass::conservative,
            .purpose = "A published periodic orbit (Hairer, Norsett & Wanner I, II.0): after one period the "
                       "state returns to its start, a truth with no error bar; Coriolis forces depend on "
                       "velocity.",
            // One period from the close pass by the Moon at t = 0 back to it at T: 1700 to
            // 17000 steps (dt 1e-2 to 1e-3); Newton-based solvers stop at 3e-3. Kept short for
            // the suite's cost (README, "What a scene costs the suite").
            .convergence = StepSweep{.horizon = {.periods = 1}, .dt_min = 1e-4, .dt_max = 2e-3,
                                     .newton_dt_min = 3e-4},
            .work_precision = StepSweep{.horizon = {.periods = 1}, .dt_min = 1e-4, .dt_max = 2e-3,
                                        .newton_dt_min = 3e-4},
            // The Jacobi integral over one orbit (quick) and three at 2e4 steps an orbit.
            .energy = LongRun{.dt = {.per_period = 20000}, .quick = {.periods = 1}, .full = {.periods = 3}},
            .portrait = Portrait{.a = "x", .b = "y", .a_label = "x (Earth-Moon distance)",
                                 .b_label = "y (Earth-Moon distance)", .dt = {.per_period = 20000},
                                 .quick = {.periods = 1}, .full = {.periods = 1}, .equal_scale = true,
                                 .in_space = true}}}};
}

}  // namespace solverlab
