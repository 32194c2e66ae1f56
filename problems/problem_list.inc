// One line per problem: SOLVERLAB_PROBLEM(function) where problems/<file>.cpp defines
// `ProblemEntry function();`. The order here is the order of `solverlab list`.
SOLVERLAB_PROBLEM(harmonic_problem)
SOLVERLAB_PROBLEM(dahlquist_problem)
