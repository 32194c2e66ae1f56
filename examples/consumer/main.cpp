// A solver of one's own, registered at run time and checked by `solverlab check`, the battery
// every built-in solver passes (experiments/metrics/solver_check.h), through the program's
// exported entry point solverlab::run_cli (cli/run_cli.h): this program is the solverlab
// command line with one more solver.
//   ./consumer check heun            every check, PASS/FAIL; exit 1 if a declared property fails
//   ./consumer                       the same as `./consumer check heun`
//   ./consumer suite --quick --only convergence --out DIR   heun measured beside the built-in solvers
//   ./consumer converge harmonic --solver heun ...   any other command
#include "cli/run_cli.h"
#include "heun.h"
#include "solvers/registry.h"

int main(int argc, char** argv) {
  // From here on "heun" is a solver like rk4: make_solver, solver_registry(), every command.
  solverlab::register_solver(consumer::heun_entry("heun", "consumer"));
  if (argc > 1) return solverlab::run_cli(argc, argv);
  char check[] = "check", heun[] = "heun";
  char* args[] = {argv[0], check, heun, nullptr};
  return solverlab::run_cli(3, args);
}
