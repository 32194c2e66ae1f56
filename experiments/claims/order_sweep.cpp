#include "experiments/claims/order_sweep.h"

#include <cmath>

namespace solverlab {

const std::vector<OrderScene>& order_scenes() {
  static const std::vector<OrderScene> scenes = {
      {"harmonic", "harmonic", {}, 1e-4, 0.2, 10},
      {"harmonic x0=0 v0=1", "harmonic", {"x0=0", "v0=1"}, 1e-4, 0.2, 10},
      {"forced-oscillator", "forced-oscillator", {}, 1e-4, 0.2, 10},
      // First-order methods reach the asymptotic window (errors < 0.1) on the e = 0.6 orbit
      // only below dt = 4e-5; below 1e-5 position-verlet's difference-quotient velocity
      // loses digits to rounding faster than the floor estimate foresees (order 1.64 at 5e-6).
      {"kepler e=0.3", "kepler", {"eccentricity=0.3"}, 1e-5, 2e-2, 2 * M_PI, 12},
      {"kepler e=0.6", "kepler", {"eccentricity=0.6"}, 1e-5, 2e-2, 2 * M_PI, 12},
      {"spring-pendulum", "spring-pendulum", {}, 1e-4, 2e-2, 2},
  };
  return scenes;
}

const OrderScene& plotted_order_scene() { return order_scenes()[4]; }

std::string plotted_order_scene_text() {
  return plotted_order_scene().label + " (one of the " + std::to_string(order_scenes().size()) + " scenes decided)";
}

std::string order_scenes_text() {
  std::string s;
  for (const auto& scene : order_scenes())
    s += (s.empty() ? "" : ", ") + scene.label + " (T=" +
         (scene.t_end == 2 * M_PI ? std::string("2pi") : num(scene.t_end)) + ", " + std::to_string(scene.points) +
         " log-spaced dt in " + num(scene.dt_lo) + ".." + num(scene.dt_hi) + ")";
  return s;
}

OrderFit scene_order(const OrderScene& scene, const std::string& solver) {
  return fitted_order(scene.problem, scene.settings, solver, log_space(scene.dt_lo, scene.dt_hi, scene.points),
                      scene.t_end);
}

void add_order_cases(Observation& o, const ClaimContext& ctx, const std::string& solver,
                     OrderRange window, const std::string& series) {
  for (const auto& scene : order_scenes()) {
    const OrderFit f = scene_order(scene, ctx.solver(solver));
    o.evidence.push_back({scene.label + " order " + solver, f.order});
    if (&scene == &plotted_order_scene() && !series.empty()) add_series(o, series, f.dts, f.errors);
    o.cases.push_back({scene.label + " " + solver, "fitted order", f.order, holds_if(window.has(f.order))});
  }
}

}  // namespace solverlab
