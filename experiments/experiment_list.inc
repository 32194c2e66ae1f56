// One line per experiment: SOLVERLAB_EXPERIMENT(function), where experiments/<name>_experiment.cpp
// defines `Experiment function();`. The order here is the order of the suite and the report.
SOLVERLAB_EXPERIMENT(convergence_experiment)
SOLVERLAB_EXPERIMENT(energy_experiment)
SOLVERLAB_EXPERIMENT(stability_experiment)
SOLVERLAB_EXPERIMENT(stability_regions_experiment)
SOLVERLAB_EXPERIMENT(work_precision_experiment)
SOLVERLAB_EXPERIMENT(stiffness_experiment)
SOLVERLAB_EXPERIMENT(backwind_iterations_experiment)
SOLVERLAB_EXPERIMENT(bounces_experiment)
SOLVERLAB_EXPERIMENT(verlet_start_experiment)
SOLVERLAB_EXPERIMENT(trajectories_experiment)
SOLVERLAB_EXPERIMENT(animations_experiment)
SOLVERLAB_EXPERIMENT(claims_experiment)
