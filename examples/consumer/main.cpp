// A solver of one's own, registered at run time and checked by `solverlab check`, the battery
// every built-in solver passes (experiments/metrics/solver_check.h), through the program's
// exported entry point solverlab::run_cli (cli/run_cli.h): this program is the solverlab
// command line with one more solver.
//   ./consumer check heun            every check, PASS/FAIL; exit 1 if a declared property fails
//   ./consumer                       the same as `./consumer check heun`
//   ./consumer suite --quick --only convergence --out DIR   heun measured beside the built-in solvers
//   ./consumer converge harmonic --solver heun ...   any other command
#include <memory>

#include "cli/run_cli.h"
#include "solvers/registry.h"

using namespace solverlab;

// Heun's method, the explicit trapezoidal rule (a name not in the compiled-in registry):
//   k1 = f(t, s1);  k2 = f(t + h, s1 + h k1);  s2 = s1 + (h/2)(k1 + k2)
// Order 2, 2 f-evaluations per step, R(z) = 1 + z + z^2/2. Source: K. Heun, Z. Math. Phys.
// 45 (1900) 23-38; Hairer, Norsett & Wanner, Solving ODEs I, II.1.
class Heun final : public Solver {
 public:
  int order() const override { return 2; }
  int f_evals_per_step() const override { return 2; }
  void reset(System& sys, double, const State&, double) override {
    for (State* v : {&k1_, &k2_, &stage_}) v->resize(sys.dim());
  }
  StepResult step(System& sys, double t, const State& s1, double h, State& s2) override {
    sys.f(t, s1, k1_);
    stage_ = s1 + h * k1_;
    sys.f(t + h, stage_, k2_);
    s2 = s1 + (h / 2) * (k1_ + k2_);
    return {};
  }

 private:
  State k1_, k2_, stage_;  // sized in reset(): step() never allocates
};

int main(int argc, char** argv) {
  // From here on "heun" is a solver like rk4: make_solver, solver_registry(), every command.
  // Its properties, declared as a built-in solver's are: `check` holds it to this R(z), and
  // the stability-regions figure draws its analytic boundary from it.
  SolverProperties properties;
  properties.stability_function = [](const Parameters&) { return RationalFunction{taylor_exp(2)}; };
  register_solver({"heun", "Heun's method (explicit trapezoidal rule)", "consumer", {},
                   [](const Parameters&) { return std::make_unique<Heun>(); }, properties});
  if (argc > 1) return run_cli(argc, argv);
  char check[] = "check", heun[] = "heun";
  char* args[] = {argv[0], check, heun, nullptr};
  return run_cli(3, args);
}
