// The measurements of the verlet-start experiment (experiments/verlet_start_experiment.cpp),
// exposed so that tests/verlet_start_experiment_test.cpp can check them against theory.
#pragma once

#include <string>
#include <vector>

#include "experiments/case_helpers.h"
#include "experiments/metrics/convergence.h"
#include "experiments/simulation.h"

namespace solverlab {

struct StartScene {
  Scene scene;
  std::string key;           // for table names: "harmonic-rest", "harmonic-moving", "kepler"
  double dt, t_trace;        // the error-against-time run
  std::string dt_label;      // dt for titles
  double t_converge;         // the convergence horizon
  double dt_min, dt_max;     // the convergence sweep
  std::string t_converge_text;  // "10 time units", "1 period"
};

// Every scene that declares a verlet-start study (experiments/suite_use.h, StartStudy), once per
// variant: harmonic (x0 = 1, v0 = 0), harmonic v0 = 1, kepler (e = 0.6); each has an exact solution.
std::vector<StartScene> start_scenes();
// For each multistep solver that declares a one-step twin (SolverProperties::one_step_twin)
// and has a `start` option: the twin (the reference line), then the solver with each start
// (velocity-verlet, then position-verlet:start=extrapolate and :start=motionless).
std::vector<std::string> start_solvers();

// One recorded point: max-norm error of the state and of the positions against the exact
// solution, and the signed relative energy error (E - E0)/E_scale.
struct StartSample {
  long step = 0;
  double t = 0, error = 0, position_error = 0, energy_error = 0;
};
struct StartTrace {
  std::vector<StartSample> samples;  // step 0, every `every`-th step, and the last finite step
  RunResult run;
};
StartTrace trace_against_exact(const Problem& problem, const std::string& solver, double dt,
                               double t_end, long every);

// The convergence sweep of one solver on one scene (converge(): order fitted over the
// asymptotic window), with `count` log-spaced dts in [dt_min, dt_max].
Convergence start_convergence(const StartScene& scene, const std::string& solver, int count);
// The fitted order for the report: "2.00", or "none (...)" saying why there is none.
std::string order_text(const Convergence& c);

}  // namespace solverlab
