// How the suite runs rope-chain (problems/rope_chain.cpp): its class, what it is for, and
// the horizons and steps of the experiments it is in (experiments/suite_use.h).
#include <cmath>

#include "experiments/scene_uses.h"

namespace solverlab {

SceneUses rope_chain_uses() {
  return {"rope-chain",
          {{.settings = {"masses=10"},
            .scene_class = SceneClass::conservative,
            .purpose = "The rope chain: ten masses on springs falling from rest, its highest frequency "
                       "199 rad/s, undamped: its energy over a long run.",
            // symplectic-euler's O(dt) term overtakes its O(dt^2) one only below dt ~ 1e-4: the full
            // run goes down to 1e-5 to show it (the quick one stays cheap, 10x less).
            .convergence = StepSweep{.horizon = {.time = 1}, .dt_min = 1e-4, .dt_max = 4e-3, .dt_min_full = 1e-5},
            // The whipping rope needs small steps at every order (rk4 at 6e-4: 2e-4 error), so every
            // explicit solver sweeps the whole range; Newton-based solvers (~0.1 ms a step here)
            // stop at 4e-4 to keep the experiment inside its time budget.
            .work_precision = StepSweep{.horizon = {.time = 2}, .dt_min = 1e-4, .dt_max = 1e-2,
                                        .newton_dt_min = 4e-4, .order_scale = INFINITY},
            // T = 50 (quick 20: the rope's first swings are a transient over which even symplectic
            // errors grow); omega dt = 0.2 at 199 rad/s, 10x inside velocity Verlet's limit.
            .energy = LongRun{.dt = {.time = 1e-3}, .quick = {.time = 20}, .full = {.time = 50}},
            // At dt = 0.002 (omega dt = 0.4) euler blows up before the last instant.
            .snapshots = Snapshots{.dt = {.time = 0.002}, .spacing = 0.4, .instants = 6},
            // omega dt = 0.4 at the highest frequency: euler blows up, implicit-euler damps the
            // fast modes, the symplectic ones swing.
            .animation = AnimationUse{.solvers = {"euler", "symplectic-euler", "velocity-verlet", "implicit-euler"},
                                      .dt = {.time = 0.002}, .span = {.time = 2}, .columns = 2},
            // Four decades of K on the undamped chain: omega_max ~ 2 n sqrt(K/M) runs from ~200 to ~20000
            // rad/s, so an explicit solver's stable step shrinks 100x while an implicit one's is set by the
            // 1e-3 accuracy. (On the damped stiff preset the dashpots' -(C/K) omega^2 ~ -4 n^2 C/M would
            // set the explicit step at every K.)
            .stiffness = StiffnessSweep{.parameter = "stiffness", .full = {1e2, 1e3, 1e4, 1e5, 1e6},
                                        .quick = {1e2, 1e4, 1e6}, .horizon = {.time = 0.5}, .target_error = 1e-3,
                                        .max_steps_full = 200000, .max_steps_quick = 8000}},
           // The stiff preset: a nearly inextensible rope on stiff damped springs. K = 1e7 puts the
           // fastest longitudinal mode at ~62500 rad/s against the swing's 3.7 rad/s (ratio 1.7e4, from
           // the Jacobian's eigenvalues at the hanging equilibrium: tests/stiff_rope_test.cpp); C = 300
           // damps the longitudinal modes (zeta ~ (C/K) omega/2: ~1 at the fastest, 0.07 at the slowest,
           // which still dies out at ~330 1/s) and leaves the swing nearly undamped, so by T = 0.25 s the
           // error at the horizon is the slow motion's. An explicit solver needs dt below ~4e-5 whatever
           // accuracy is asked; an implicit one is limited by the swing's accuracy alone.
           {.settings = {"masses=10", "stiffness=1e7", "damping=300"},
            .preset = "stiff",
            .scene_class = SceneClass::stiff,
            .purpose = "The stiff rope: the same chain with K = 1e7 and damping C = 300 (fastest mode about "
                       "62500 rad/s, 1.7e4 times its slow swing), stiffer and longer chains for the stability limits.",
            // T = 0.25 s: the fast modes are gone by ~0.02 s, so the error there is the swing's (0.5 s
            // cost the quick suite 7 s more CPU than the K = 1e4 preset did, measured 2026-12-24).
            .convergence = StepSweep{.horizon = {.time = 0.25}, .dt_min = 2e-5, .dt_max = 1e-3},
            .work_precision = StepSweep{.horizon = {.time = 0.25}, .dt_min = 2e-5, .dt_max = 1e-2,
                                        .newton_dt_min = 1e-4, .order_scale = INFINITY},
            // K outer, n inner: omega_max ~ 2 n sqrt(K) then increases along the table.
            // The undamped chains (damping=0 over the preset's): stability limits of conservative scenes.
            .stability = StabilitySweep{
                .full = {{"masses=4", "stiffness=1e2", "damping=0"}, {"masses=8", "stiffness=1e2", "damping=0"},
                         {"masses=16", "stiffness=1e2", "damping=0"}, {"masses=32", "stiffness=1e2", "damping=0"},
                         {"masses=4", "stiffness=1e4", "damping=0"}, {"masses=8", "stiffness=1e4", "damping=0"},
                         {"masses=16", "stiffness=1e4", "damping=0"}, {"masses=32", "stiffness=1e4", "damping=0"}},
                .quick = {{"masses=4", "stiffness=1e2", "damping=0"}, {"masses=16", "stiffness=1e2", "damping=0"},
                          {"masses=4", "stiffness=1e4", "damping=0"}, {"masses=16", "stiffness=1e4", "damping=0"}}},
}}};
}

}  // namespace solverlab
