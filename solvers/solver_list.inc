// The registry: one line per solver, SOLVERLAB_SOLVER(function), where the solver's own
// file defines `SolverEntry function();`. The order here is the order of `solverlab list`.
SOLVERLAB_SOLVER(euler_solver)
SOLVERLAB_SOLVER(midpoint_solver)
SOLVERLAB_SOLVER(rk3_solver)
SOLVERLAB_SOLVER(rk4_solver)
SOLVERLAB_SOLVER(ab2_solver)
SOLVERLAB_SOLVER(backwind_euler_solver)
SOLVERLAB_SOLVER(backwind_midpoint_solver)
SOLVERLAB_SOLVER(velocity_verlet_solver)
SOLVERLAB_SOLVER(position_verlet_solver)
SOLVERLAB_SOLVER(symplectic_euler_solver)
SOLVERLAB_SOLVER(implicit_euler_solver)
SOLVERLAB_SOLVER(implicit_midpoint_solver)
