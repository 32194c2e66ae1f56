// One line per scene the suite runs: SOLVERLAB_SCENE_USES(function) where
// experiments/scene_uses/<file>.cpp defines `SceneUses function();` (the file named after the
// scene's file in problems/). The experiments iterate over problem_registry(), so this list's
// order does not matter.
SOLVERLAB_SCENE_USES(harmonic_uses)
SOLVERLAB_SCENE_USES(dahlquist_uses)
SOLVERLAB_SCENE_USES(forced_oscillator_uses)
SOLVERLAB_SCENE_USES(kepler_uses)
SOLVERLAB_SCENE_USES(spring_pendulum_uses)
SOLVERLAB_SCENE_USES(rope_chain_uses)
SOLVERLAB_SCENE_USES(bouncing_ball_uses)
SOLVERLAB_SCENE_USES(arenstorf_uses)
SOLVERLAB_SCENE_USES(pleiades_uses)
