// animations — the lecture's scenes in motion (issue 15, item 2): one GIF per scene, one
// small panel per solver on the same axes and scale, in step, each panel printing the time
// and its solver's relative energy error (experiments/animation.h: what is drawn, the
// energy rule, gnuplot's `gif animate`). The same in the quick and the full suite:
//   animation-kepler         e = 0.6, dt = 2π/200, 3 orbits, 51 frames: euler spirals out,
//                            implicit-euler falls in, midpoint drifts, rk4 and
//                            velocity-verlet stay on the ellipse (the exact orbit in grey);
//   animation-rope-chain     10 masses, dt = 0.002 s (w dt = 0.4 at the highest frequency),
//                            2 s, 51 frames: euler blows up, symplectic-euler, velocity-verlet
//                            and implicit-euler (which damps the fast modes) fall;
//   animation-bouncing-ball  drag 0 (exact law in grey), dt = 0.02 s, 4 s, 51 frames, the
//                            course's headline solvers (SolverProperties::showcase 1) each with
//                            the course's contacts (repair after the step: the ball sinks below
//                            the floor, bounces late) beside event contacts (bounce at the
//                            crossing).
// The kepler and rope solvers are the ones issue 15 names for the lecture, by name.
#include <numbers>

#include "experiments/animation.h"
#include "experiments/case_helpers.h"
#include "problems/registry.h"

namespace solverlab {
namespace {

std::vector<AnimationPanel> panels_of(const std::vector<std::string>& solvers) {
  std::vector<AnimationPanel> panels;
  for (const auto& s : solvers) panels.push_back({s, s});
  return panels;
}

std::vector<Animation> animations() {
  const double orbit = 2 * std::numbers::pi;
  constexpr int frames = 51;  // 50 intervals: a whole number of steps (and samples) each
  const Animation kepler{.name = "animation-kepler",
                         .title = "Kepler orbit (e = 0.6), dt = 2π/200, 3 orbits",
                         .problem = "kepler",
                         .settings = {},
                         .panels = panels_of({"euler", "midpoint", "rk4", "velocity-verlet", "implicit-euler"}),
                         .dt = orbit / 200,
                         .t_end = 3 * orbit,
                         .frames = frames};
  const Animation rope{.name = "animation-rope-chain",
                       .title = "Rope chain (10 masses), dt = 0.002 s",
                       .problem = "rope-chain",
                       .settings = {"masses=10"},
                       .panels = panels_of({"euler", "symplectic-euler", "velocity-verlet", "implicit-euler"}),
                       .dt = 0.002,
                       .t_end = 2,
                       .frames = frames,
                       .columns = 2};
  // The course's headline solvers, each with the course's contacts and with event contacts.
  std::vector<AnimationPanel> ball_panels;
  for (const auto& solver : showcase_solvers(1))
    for (const std::string contact : {"course", "event"})
      ball_panels.push_back({solver + " (" + contact + " contacts)", solver, {"contact=" + contact}});
  const Animation ball{.name = "animation-bouncing-ball",
                       .title = "Bouncing ball (e = 0.8), dt = 0.02 s",
                       .problem = "bouncing-ball",
                       .settings = {"drag=0"},
                       .panels = ball_panels,
                       .dt = 0.02,
                       .t_end = 4,
                       .frames = frames,
                       .columns = 2};
  return {kepler, rope, ball};
}

std::vector<Case> cases(const SuiteConfig&) {
  std::vector<Case> all;
  for (const auto& a : animations()) {
    if (make_problem(a.problem, a.settings)->has_exact())
      all.push_back({"animations/" + a.name + "/exact", a.name, animation_header(), [a] { return exact_rows(a); }});
    for (size_t i = 1; i <= a.panels.size(); ++i) {
      const AnimationPanel& p = a.panels[i - 1];
      std::string id = "animations/" + a.name + "/" + p.solver;
      for (const auto& setting : p.settings) id += "-" + setting.substr(setting.find('=') + 1);  // contact=event: -event
      all.push_back({id, a.name, animation_header(), [a, i] { return animation_rows(a, i); }});
    }
  }
  return all;
}

std::vector<Figure> figures(const Tables& tables) {
  std::vector<Figure> all;
  for (const auto& a : animations())
    if (auto it = tables.find(a.name); it != tables.end()) all.push_back(animation_figure(a, it->second));
  return all;
}

}  // namespace

Experiment animations_experiment() {
  return {"animations", "Animations: the lecture's scenes in motion, one panel per solver",
          "Animated GIFs drawn by gnuplot's gif terminal, one frame per instant, one panel per solver on the same "
          "axes and scale, each printing the time and the solver's relative energy error: kepler (e = 0.6, "
          "dt = 2π/200, 3 orbits), the rope chain (10 masses, dt = 0.002 s, 2 s) and the bouncing ball with the "
          "course's contacts against event contacts (dt = 0.02 s, 4 s).",
          cases, figures};
}

}  // namespace solverlab
