// How the suite runs spring-pendulum (problems/spring_pendulum.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include <cmath>

#include "experiments/scene_uses.h"
#include "problems/problem.h"

namespace solverlab {

SceneUses spring_pendulum_uses() {
  return {"spring-pendulum",
          {{.scene_class = SceneClass::conservative,
            .purpose = "A swinging spring: two coupled modes (swing and stretch) and chaos at large "
                       "amplitude; no exact solution.",
            .convergence = StepSweep{.horizon = {.time = 5}, .dt_min = 2e-4, .dt_max = 0.02},
            .work_precision = StepSweep{.horizon = {.time = 10}, .dt_min = 2e-4, .dt_max = 0.02},
            // The spring's omega dt = sqrt(k/m) dt = 0.063.
            .energy = LongRun{.dt = {.time = 0.01}, .quick = {.time = 50}, .full = {.time = 500}},
            // omega dt = 0.32 for the spring: the solvers' portraits part within a few swings.
            .portrait = Portrait{.a = "angle", .b = "stretch", .a_label = "angle from straight down (rad)",
                                 .b_label = "stretch |r| - L_0 (m)", .dt = {.time = 0.05}, .quick = {.time = 6},
                                 .full = {.time = 6},
                                 .coordinates = [](const Problem& p, const Eigen::VectorXd& s) {
                                   return std::pair{std::atan2(s[0], -s[1]),
                                                    std::hypot(s[0], s[1]) - p.parameters().get("rest_length")};
                                 }}}}};
}

}  // namespace solverlab
