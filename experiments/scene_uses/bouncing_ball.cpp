// How the suite runs bouncing-ball (problems/bouncing_ball.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses bouncing_ball_uses() {
  return {"bouncing-ball",
          {{.scene_class = SceneClass::contacts,
            .purpose = "The bouncing ball: the course's contact repair against located contacts, and "
                       "apex heights against the exact law.",
            // The headline solvers, each with the course's repair (the ball sinks below the floor,
            // bounces late) beside the crossing located in the step.
            .animation = AnimationUse{.variants = {{"contact=course"}, {"contact=event"}}, .settings = {"drag=0"},
                                      .dt = {.time = 0.02}, .span = {.time = 4}, .columns = 2},
            // Dropped from rest under linear drag: the law stays exact (problems/ball_flight.h), and a
            // method's error in flight shows (drag-free, every method of order >= 2 is exact on the
            // parabolas, so they all tie). k = 0.5 1/s: a terminal speed of 19.6 m/s; the ball meets
            // the floor at 4.10 m/s (4.43 drag-free) and rests at impact 18, t = 3.08 s, inside 5 s.
            .bounces = BounceStudy{.settings = {"vx0=0", "drag=0", "linear_drag=0.5"}, .horizon = {.time = 5},
                                   .trajectory = {.time = 2}, .dts = {1e-2, 1e-3}}}}};
}

}  // namespace solverlab
