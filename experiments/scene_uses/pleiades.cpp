// How the suite runs pleiades (problems/pleiades.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses pleiades_uses() {
  return {"pleiades",
          {{.scene_class = SceneClass::smooth,
            .purpose = "A published test problem (PLEI, Test Set for IVP Solvers): seven stars with close "
                       "encounters, whose state at t = 3 is published to 16 digits.",
            // 1000 to 30000 steps over [0, 3]; Newton-based solvers (a 28 x 28 factorisation a
            // step) stop at 1e-3, as work-precision's budget.
            .convergence = StepSweep{.horizon = {.time = 3}, .dt_min = 1e-4, .dt_max = 3e-3, .newton_dt_min = 1e-3},
            .work_precision = StepSweep{.horizon = {.time = 3}, .dt_min = 1e-4, .dt_max = 3e-3, .newton_dt_min = 1e-3},
            .portrait = Portrait{.a = "x7", .b = "y7", .a_label = "x of star 7", .b_label = "y of star 7",
                                 .dt = {.time = 1e-3}, .quick = {.time = 3}, .full = {.time = 3},
                                 .equal_scale = true, .in_space = true}}}};
}

}  // namespace solverlab
