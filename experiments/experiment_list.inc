// One line per experiment: SOLVERLAB_EXPERIMENT(function), where experiments/<name>_experiment.cpp
// defines `Experiment function();`. The order here is the order of the suite and the report.
SOLVERLAB_EXPERIMENT(convergence_experiment)
SOLVERLAB_EXPERIMENT(claims_experiment)
