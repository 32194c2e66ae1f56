// The trajectories experiment's scenes and runs (experiments/suite_use.h declares them), shared by
// trajectories_experiment.cpp (running the cases into tables) and trajectories_figures.cpp
// (describing the figures, experiments/figure.h, from those tables).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiments/case_helpers.h"
#include "experiments/experiment.h"

namespace solverlab {

inline constexpr double trajectory_adaptive_tol = 1e-6;

// A scene drawn in panels: two coordinates of its state against each other, as the scene
// declares them (experiments/suite_use.h, Portrait).
struct PhaseScene {
  std::string name;  // figure and table: "trajectory-<problem>" for a path in space, else "phase-<problem>"
  Scene scene;
  Portrait portrait;
  double dt = 0;
  std::string dt_label;
  double t_quick = 0, t_full = 0;
  std::string a, b;   // the drawn coordinates' columns
  bool exact = true;  // the grey curve is the exact solution (else the reference)
};
std::vector<PhaseScene> phase_scenes();
// "exact" or "reference": the grey curve's value of the solver column.
std::string reference_name(const PhaseScene& s);

// Phase error (a scene that declares it): per declared order, a symplectic and a
// non-symplectic explicit one-step solver of that order, chosen from their properties
// (first_explicit_one_step), at its steps a period.
struct PhaseErrorRun {
  Scene scene;
  std::string table;  // "phase-error-<scene>"
  PhaseErrorStudy study;
  std::string solver;
  int order, steps_per_orbit;
  bool symplectic;
};
std::vector<PhaseErrorRun> phase_error_runs();

using ChainScene = Declared<Snapshots>;
std::vector<ChainScene> chain_scenes();

using BounceScene = Declared<BounceStudy>;
std::vector<BounceScene> bounce_scenes();
extern const std::vector<std::string> contact_rules;  // "course", "event"
std::vector<std::string> contacts_of(const std::string& solver);  // an adaptive one: "event" only
Scene study_scene(const BounceScene& b);  // the scene with the study's settings
std::unique_ptr<Problem> ball_of(const BounceScene& b, const std::string& contact);

// "odeint-rkf78 at rtol = atol = 1e-13": the tight reference, as captions name it.
std::string reference_words();
// "; odeint-dopri5 adaptive at rtol = atol = 1e-06": the panels' adaptive solvers, for captions.
std::string adaptive_words();

std::vector<Figure> trajectories_figures(const Tables& tables);

}  // namespace solverlab
