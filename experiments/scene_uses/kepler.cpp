// How the suite runs kepler (problems/kepler.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses kepler_uses() {
  return {"kepler",
          {{.scene_class = SceneClass::conservative,
            .purpose = "The orbiting moon (e = 0.6): a close pericentre pass every period, energy and "
                       "angular momentum over many orbits.",
            .convergence = StepSweep{.horizon = {.periods = 1}, .dt_min = 2e-4, .dt_max = 0.05},
            .work_precision = StepSweep{.horizon = {.periods = 5}, .dt_min = 2e-4, .dt_max = 0.05},
            // 400 steps an orbit: omega dt = 0.088 at pericentre (highest_frequency() 5.6), far
            // inside the imaginary-axis intervals of rk3, rk4 and the Verlets.
            .energy = LongRun{.dt = {.per_period = 400}, .quick = {.periods = 50}, .full = {.periods = 1000}},
            // 200 steps an orbit: Euler's and implicit Euler's orbits leave the ellipse within a
            // few orbits while the symplectic ones precess about it.
            .portrait = Portrait{.a = "x", .b = "y", .a_label = "x", .b_label = "y", .dt = {.per_period = 200},
                                 .quick = {.periods = 10}, .full = {.periods = 20}, .equal_scale = true, .in_space = true},
            // 200 steps an orbit, 3 orbits: euler spirals out, implicit-euler falls in, midpoint
            // drifts, rk4 and velocity-verlet stay on the ellipse.
            .animation = AnimationUse{.solvers = {"euler", "midpoint", "rk4", "velocity-verlet", "implicit-euler"},
                                      .dt = {.per_period = 200}, .span = {.periods = 3}},
            // It starts at pericentre with |v| = 2: from rest the moon would fall into the centre.
            .verlet_start = StartStudy{.dt = {.per_period = 400}, .trace = {.periods = 10}, .converge = {.periods = 1},
                                       .dt_min = 2e-4, .dt_max = 0.02},
            .iterations = IterationStudy{.horizon = {.periods = 1}, .dts = {0.01, 0.003, 0.001}},
            // Orders 2 and 4 at steps where the errors stay well above round-off over 10^4 orbits.
            .phase_error = PhaseErrorStudy{.order_steps = {{2, 2000}, {4, 400}}, .periods_quick = 1000,
                                           .periods_full = 10000, .samples = 120}},
           // The extremes: closer pericentre passes, fixed steps against adaptive ones.
           // Pericentre at 1 - e, where highest_frequency() is 44 (e = 0.9) and 1400 (e = 0.99):
           // a fixed step must resolve that pass all orbit long, an adaptive one only there.
           // The steps run from omega dt ~ 0.4 at pericentre down 2 to 3 decades; Newton-based solvers
           // stop 1 decade short (their steps cost ~50x an f-evaluation). At e = 0.99, one orbit: its
           // full sweep over 3 took 228 s of CPU here (2026-12-17), most of the work-precision run.
           {.settings = {"eccentricity=0.9"},
            .preset = "e0.9",
            .scene_class = SceneClass::extreme,
            .purpose = "The orbiting moon at e = 0.9: a pericentre pass 10x closer than at e = 0.6; fixed "
                       "steps must resolve it all orbit long.",
            .work_precision = StepSweep{.horizon = {.periods = 3}, .dt_min = 1e-5, .dt_max = 0.01, .newton_dt_min = 1e-4}},
           {.settings = {"eccentricity=0.99"},
            .preset = "e0.99",
            .scene_class = SceneClass::extreme,
            .purpose = "The orbiting moon at e = 0.99: the pericentre pass is 2000x faster in angle than "
                       "the apocentre; where adaptive steps pay off.",
            .work_precision = StepSweep{.horizon = {.periods = 1}, .dt_min = 3e-6, .dt_max = 3e-4, .newton_dt_min = 1e-5}}}};
}

}  // namespace solverlab
