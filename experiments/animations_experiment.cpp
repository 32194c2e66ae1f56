// animations — the lecture's scenes in motion: one GIF per scene, one
// small panel per solver on the same axes and scale, in step, each panel printing the time
// and its solver's relative energy error (experiments/animation.h: what is drawn, the
// energy rule; reports/ draws the frames as a GIF). The same in the quick and the full suite:
// one animation-<scene> for every scene that declares an animation (experiments/suite_use.h,
// AnimationUse: its solvers, variants, step and span; 51 frames each). Today:
//   animation-kepler         e = 0.6, dt = period/200, 3 orbits: euler spirals out,
//                            implicit-euler falls in, midpoint drifts, rk4 and
//                            velocity-verlet stay on the ellipse (the exact orbit in grey);
//   animation-rope-chain     10 masses, dt = 0.002 s (w dt = 0.4 at the highest frequency),
//                            2 s: euler blows up, symplectic-euler, velocity-verlet and
//                            implicit-euler (which damps the fast modes) fall;
//   animation-bouncing-ball  drag 0 (exact law in grey), dt = 0.02 s, 4 s, the course's
//                            headline solvers (SolverProperties::showcase 1) each with the
//                            course's contacts (repair after the step: the ball sinks below
//                            the floor, bounces late) beside event contacts (bounce at the
//                            crossing).
#include "experiments/animation.h"
#include "experiments/case_helpers.h"
#include "problems/registry.h"
#include "support/names.h"

namespace solverlab {
namespace {

// One animation per scene that declares one (experiments/suite_use.h, AnimationUse): its solvers
// (the course's headline ones when it names none), each once per variant.
std::vector<Animation> animations() {
  constexpr int frames = 51;  // 50 intervals: a whole number of steps (and samples) each
  std::vector<Animation> all;
  for (const auto& d : declared_scenes(&SuiteUse::animation)) {
    const AnimationUse& use = d.use;
    std::vector<std::string> settings = d.scene.settings;
    settings.insert(settings.end(), use.settings.begin(), use.settings.end());
    const auto problem = make_problem(d.scene.problem, settings);
    const auto solvers = use.solvers.empty() ? showcase_solvers(1) : use.solvers;
    std::vector<AnimationPanel> panels;
    for (const auto& solver : solvers) {
      if (use.variants.empty()) panels.push_back({solver, solver});
      for (const auto& variant : use.variants) {
        std::string values;  // "contact=event" -> "event"
        for (const auto& kv : variant) values += (values.empty() ? "" : ", ") + kv.substr(kv.find('=') + 1);
        panels.push_back({solver + " (" + values + ")", solver, variant});
      }
    }
    const std::string label = Scene{d.scene.problem, settings}.label();
    all.push_back({.name = "animation-" + d.scene.table_name(),
                   .title = label + ", dt = " + use.dt.text(*problem) + ", " + use.span.text(*problem),
                   .problem = d.scene.problem,
                   .settings = settings,
                   .panels = panels,
                   .dt = use.dt.in_time(*problem),
                   .t_end = use.span.in_time(*problem),
                   .frames = frames,
                   .columns = use.columns});
  }
  return all;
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
  return figure_per_table(animations(), tables, [](const auto& a) { return a.name; }, animation_figure);
}

}  // namespace

Experiment animations_experiment() {
  return {"animations", "Animations: the lecture's scenes in motion, one panel per solver",
          "Animated GIFs, one frame per instant, one panel per solver on the same "
          "axes and scale, each printing the time and the solver's relative energy error: " +
              [] {
                std::string text;
                for (const auto& a : animations()) text += (text.empty() ? "" : "; ") + a.title;
                return text;
              }() +
              ".",
          cases, figures};
}

}  // namespace solverlab
