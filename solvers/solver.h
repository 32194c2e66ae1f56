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
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "support/parameters.h"
#include "solvers/stability_function.h"
#include "solvers/system.h"

namespace solverlab {

struct StepResult {
  bool ok = true;
  std::string failure;  // why the step could not be taken (Newton did not converge, ...)
  static StepResult fail(std::string why) { return {false, std::move(why)}; }
};

struct SolverProperties;
struct SolverEntry;

class Solver {
 public:
  virtual ~Solver() = default;

  // What the method is, as its entry declares it (SolverProperties), at this solver's options.
  int order() const;                            // SolverProperties::order; 0: not declared
  std::optional<int> f_evals_per_step() const;  // nullopt: adaptive, iterates, or not declared
  bool is_one_step() const;                     // SolverProperties::steps == 1
  // Behaviour (which interface runs it): adaptive references (solvers/adaptive_solver.h)
  // integrate intervals, not steps.
  virtual bool is_adaptive() const { return false; }

  virtual void reset(System& sys, double t, const State& s1, double h) = 0;
  virtual void after_constraint(System& sys, double t, const State& s1, double h) {
    reset(sys, t, s1, h);
  }
  // One step from s1 at t into s2, which is never s1 (solvers build s2 while reading s1).
  virtual StepResult step(System& sys, double t, const State& s1, double h, State& s2) = 0;
  // How an implicit solver solved its linear systems in the steps since reset() (which path
  // a run took: `score`'s linear_solve); empty for a solver that solves none.
  virtual std::string linear_solve() const { return ""; }

  const std::string& name() const { return name_; }
  const Parameters& options() const { return options_; }
  std::string spec() const;  // "name" or "name:k=v,k=v", the effective options
  // Its entry's declared properties (the defaults for a solver not made by make_solver).
  const SolverProperties& properties() const;

 protected:
  // An option's effective value once the scene decides it (cvode-bdf's jacobian=analytic on
  // a scene without an analytic Jacobian runs difference quotients): spec() then echoes it.
  void set_effective_option(const std::string& option, const std::string& value) {
    options_.set(option, value, name_);
  }

 private:
  friend std::unique_ptr<Solver> make_solver(const std::string& spec);
  std::string name_;
  Parameters options_;
  const SolverEntry* entry_ = nullptr;
};

// The course's backwind corrections: a fixed-point iteration towards an implicit method,
// counted by an integer option (declared by backwind-euler and backwind-midpoint).
struct FixedPointIteration {
  std::string option = {};      // the option that counts the corrections, "iterations"
  std::string limit = {};       // the method it tends to while it contracts, with its order
  std::string contraction = {}; // where it contracts on y' = lambda y, "|1 + z| < 2"
  double real_extent = 0;       // where that region ends on the negative real axis
  double imaginary_extent = 0;  // ... and on the imaginary axis
  std::string first = {};       // what one correction gives, "Heun (order 2)"; may be empty
};

// Which solvers stand in for the exact solution where a scene has none
// (experiments/metrics/truth.h): one reference, one independent cross-check.
enum class TruthRole { none, reference, cross_check };

// A whole number a solver declares that may depend on its options: a constant
// (`.order = 4`) or a function of them (`.order = [](const Parameters& p) { ... }`:
// backwind-euler's order and cost change with its iterations). Empty: not declared (0).
class OptionDependent {
 public:
  OptionDependent() = default;
  OptionDependent(int constant) : value_([constant](const Parameters&) { return constant; }) {}
  // (enable_if, not a requires-clause: odeint_rosenbrock4.cpp includes this as C++17)
  template <class F, class = std::enable_if_t<std::is_invocable_r_v<int, const F&, const Parameters&>>>
  OptionDependent(F of_options) : value_(std::move(of_options)) {}
  bool declared() const { return bool(value_); }
  int operator()(const Parameters& options) const { return value_ ? value_(options) : 0; }

 private:
  std::function<int(const Parameters&)> value_;
};

// What a method is, as its sources state it: declared once, in the solver's own file beside
// its formula, each with its citation (the solver's virtuals are behaviour only). Every
// experiment and report groups, colours, captions and overlays by these, never by a
// solver's name; tests/solver_properties_test.cpp holds each declaration to a measurement
// of the code (tests/solver_facts_test.cpp the f-evaluations). A flag left false is not
// claimed (a method that is A-stable but does not say so is drawn as one that is not).
struct SolverProperties {
  // The order p of the global error, O(h^p), at the solver's options (Solver::order());
  // variable-order adaptive ones: the largest order they use.
  OptionDependent order = {};
  // f (or acceleration) evaluations per step once started, at the solver's options
  // (Solver::f_evals_per_step()): the first `steps` steps may cost more (a multistep start,
  // a first acceleration). Not declared for an adaptive solver or one that iterates.
  OptionDependent f_evals_per_step = {};
  // Each step iterates its equation to a tolerance (Newton, a library's stage solve): the
  // f-evaluations of a step vary with the scene and the step, so none is declared.
  bool iterates_to_convergence = false;
  // The state is [q; v] and the step uses accelerations: check_fits() refuses a scene
  // without positions.
  bool needs_mechanical = false;
  // Symplectic RKN steppers take forces of q alone: check_fits() refuses a scene with
  // velocity-dependent forces.
  bool needs_position_only_forces = false;
  // Each step solves an equation for s2 (Newton, a library's stage solve).
  bool implicit = false;
  // The step map (x, v) -> (x', v') preserves dx ^ dv on mechanical problems: a modified
  // energy is conserved, so the energy error stays bounded (Hairer, Lubich & Wanner,
  // Geometric Numerical Integration, VI.2, IX.8).
  bool symplectic = false;
  // Symmetric: a step of -h from s2 returns to s1 (GNI V.1).
  bool time_reversible = false;
  // |R(z)| <= 1 on the whole half-plane Re z <= 0 (Hairer & Wanner II, IV.3).
  bool a_stable = false;
  // 1: one-step (s2 from s1 alone); k: a k-step method that keeps k - 1 past values
  // (variable-order ones: the largest k).
  int steps = 1;
  // R(z), z = h lambda, for the solver's options (backwind's iterations change it): one
  // step on y' = lambda y multiplies y by R(z). Empty: no closed form in z alone
  // (multistep, partitioned, adaptive).
  std::function<RationalFunction(const Parameters&)> stability_function = {};
  // A linear multistep method: stable at z iff every root of rho(zeta) - z sigma(zeta)
  // has |zeta| <= 1 (Hairer, Norsett & Wanner I, III.3). Empty: not one.
  Polynomial rho = {}, sigma = {};
  // A partitioned method on x'' = -w^2 x: the trace T(nu) of its step matrix, nu = w h
  // (a two-step one: T in its recurrence q2 = T q1 - q0). With determinant 1 (symplectic)
  // it is stable iff |T| <= 2. Empty: not declared.
  Polynomial oscillator_trace = {};
  // A step of h is two steps of h/2 (GSL's fixed-step steppers): R(z) = R_1(z/2)^2.
  bool step_doubling = false;
  // Each step factors a dense Jacobian (O(n^3): slow on large scenes).
  bool dense_jacobian = false;
  // Extrapolation (Hairer, Norsett & Wanner I, II.9): ~100 f-evaluations per step.
  bool extrapolation = false;
  TruthRole truth = TruthRole::none;
  // State-sized array passes per step (reads + writes) of the hand-written update: the
  // memory-bandwidth floor of docs/performance.md. 0: not modelled.
  double state_passes = 0;
  // A multistep method: the one-step method that gives the same trajectory when its
  // history is exact (position-verlet: velocity-verlet). Empty: none.
  std::string one_step_twin = {};
  std::optional<FixedPointIteration> iteration = {};
  // The force types (problems/problem.h) on which `symplectic` and `time_reversible` hold;
  // on a scene of any other type they are not claimed (holds_for). By default the position-
  // and time-dependent ones (a(t, q): each stage at its own time keeps the step map
  // symplectic and symmetric); velocity-dependent forces (damping, Coriolis, drag) break
  // both for the partitioned methods (GNI VI.1: the flow itself preserves no dq ^ dv).
  std::vector<ForceType> symplectic_for = {ForceType::position_only, ForceType::time_dependent};
  std::vector<ForceType> time_reversible_for = {ForceType::position_only, ForceType::time_dependent};
  // The order on a scene with velocity-dependent forces where it is lower than `order`
  // (a velocity estimated from positions: position-verlet's is first order); 0: the same.
  int velocity_dependent_order = 0;
};

// The properties that hold on a scene of force type `type`: `symplectic` and
// `time_reversible` cleared where they are not declared for it (every table, figure group
// and sentence about a scene asks this, never the bare declaration).
SolverProperties holds_for(const SolverProperties& properties, ForceType type);
// The order a solver declares on a scene of force type `type` (Solver::order(), or lower
// where SolverProperties::velocity_dependent_order says so), and why it is lower ("" when
// it is not): "1 with velocity-dependent forces (2 with position-only ones)".
int order_for(const Solver& solver, ForceType type);
std::string order_condition(const Solver& solver, ForceType type);

struct SolverEntry {
  std::string name;
  std::string summary;
  std::string family;  // "hand-written", "odeint", "gsl", "sundials"
  std::function<Parameters()> options;
  std::function<std::unique_ptr<Solver>(const Parameters&)> make;
  SolverProperties properties = {};
};

}  // namespace solverlab
