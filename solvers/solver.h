// A solver: the course's solver() that makes the next state s2 from the current s1
// over one timestep h. It knows how to advance a state and nothing about any scene.
//
// Contract with the simulation loop (experiments/simulation.h):
//   reset() is called before the first step and whenever the state was changed from
//   outside (after_constraint() defaults to it); it sizes every workspace, so step()
//   never allocates. step() continues from the s2 it returned last unless reset.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "support/parameters.h"
#include "solvers/system.h"

namespace solverlab {

struct StepResult {
  bool ok = true;
  std::string failure;  // why the step could not be taken (Newton did not converge, ...)
  static StepResult fail(std::string why) { return {false, std::move(why)}; }
};

class Solver {
 public:
  virtual ~Solver() = default;

  virtual int order() const = 0;
  // f (or acceleration) evaluations per step once started; -1 when it varies (Newton).
  virtual int f_evals_per_step() const = 0;
  virtual bool needs_mechanical() const { return false; }
  // Symplectic RKN steppers take forces of q alone: problems with velocity-dependent
  // forces are refused by check_fits().
  virtual bool needs_position_only_forces() const { return false; }
  // One-step methods map s1 to s2 alone: one step on dahlquist gives R(h lambda).
  virtual bool is_one_step() const { return true; }
  // Adaptive references (solvers/adaptive_solver.h) integrate intervals, not steps.
  virtual bool is_adaptive() const { return false; }

  virtual void reset(System& sys, double t, const State& s1, double h) = 0;
  virtual void after_constraint(System& sys, double t, const State& s1, double h) {
    reset(sys, t, s1, h);
  }
  virtual StepResult step(System& sys, double t, const State& s1, double h, State& s2) = 0;

  const std::string& name() const { return name_; }
  const Parameters& options() const { return options_; }
  std::string spec() const;  // "name" or "name:k=v,k=v", the effective options

 private:
  friend std::unique_ptr<Solver> make_solver(const std::string& spec);
  std::string name_;
  Parameters options_;
};

struct SolverEntry {
  std::string name;
  std::string summary;
  std::string family;  // "hand-written", "odeint", "gsl", "sundials"
  std::function<Parameters()> options;
  std::function<std::unique_ptr<Solver>(const Parameters&)> make;
};

}  // namespace solverlab
