// Animations: one scene under several solvers side by side, one small panel per solver on the
// same axes and scale, in step, each panel printing the time and its solver's relative energy
// error. The figure is a description (experiments/figure.h): one grid of panels a frame, read
// from a table of the runs' sampled states; reports/ draws it as a GIF. Shared by the
// animations experiment and `solverlab animate`.
//
// What a panel draws, the scene's configuration in space:
//   two-dimensional point masses (position_count even): the points, linked, from the anchor
//     at Problem::anchor() where there is one (a pinned chain, a pendulum); a single free
//     point (kepler, bouncing-ball) with a short trail of its last positions;
//   otherwise (harmonic, dahlquist, ...): the phase point (s0, s1) with its trail.
// Where the problem has an exact solution, its configuration over [0, T] is drawn in grey
// beneath every panel. The relative energy error is (E(s) - E*) / energy_scale(s0), with
// E* the exact solution's energy at t where there is one (the bouncing ball loses energy
// at each impact) and E(s0) otherwise.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiments/experiment.h"
#include "problems/problem.h"

namespace solverlab {

struct AnimationPanel {
  std::string label;                    // its title's first words (the solver spec by default)
  std::string solver;                   // a solver spec
  std::vector<std::string> settings{};  // added to the scene's (e.g. contact=event)
};

struct Animation {
  std::string name;   // the figure's and table's file stem
  std::string title;  // over the grid (the scene, dt); "" says the problem and dt
  std::string problem;
  std::vector<std::string> settings;
  std::vector<AnimationPanel> panels;
  double dt = 0, t_end = 0;
  int frames = 60;
  int columns = 3;
  int delay = 10;  // hundredths of a second between frames
};

inline constexpr int min_frames = 2, max_frames = 1000;

// Throws UsageError, naming what is wrong and what is valid, for an unknown problem,
// setting or solver, no panel, a solver that does not fit the problem, dt or T not
// positive and finite or T not a whole number of steps, or frames outside [2, 1000].
// `command` prefixes the message ("animate").
void validate(const Animation& a, const std::string& command);

// The table: one row per panel, sample and drawn point. Panel 0 is the exact solution.
CsvRow animation_header();
// One panel's rows (panel index from 1), sampled `samples_per_frame` times a frame; after a
// failure (blow-up) the last finite state stays, its rows marked with the failure.
std::vector<CsvRow> animation_rows(const Animation& a, size_t panel);
// The exact solution's rows (panel 0), none when the problem has no exact solution.
std::vector<CsvRow> exact_rows(const Animation& a);
// Every row: exact first, then the panels in order.
CsvTable animation_table(const Animation& a);

// The drawn points of a state, in order.
std::vector<std::pair<double, double>> configuration(const Problem& p, const State& s);
// Samples per frame: 4 where a trail is drawn (a single point), else 1.
int samples_per_frame(const Problem& p);
// "+1.23e-03": how a panel prints a relative energy error.
std::string energy_error_text(double relative_error);

// The figure: Figure::frames, one grid of panels a frame, frame f at sample
// f * samples_per_frame; Figure::lab the scene, solvers, dt and T. The caption says what is drawn; its numbers come from the table.
Figure animation_figure(const Animation& a, const CsvTable& table);

}  // namespace solverlab
