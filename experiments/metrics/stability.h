// The largest stable dt of a solver on a problem (`solverlab stability`, the stability
// experiment). Criterion -- a run over [0, T] is unstable when, at any step:
//   the state is non-finite, or |s|_inf > 1e6 (1 + |s0|_inf), or (problems with an
//   energy) the relative energy error |E - E0| / E_scale exceeds 1, or a step fails.
// Search: from dt_max (8/omega_max when the problem knows its highest frequency, else
// T/4) halve until a stable dt is found (down to T/1e7), then bisect between it and the
// unstable one above to 0.5 %. The last step is shortened when T is not a whole number
// of steps. The search runs at T and at 4T: when the limit at 4T is below 0.8 times the
// limit at T, the "limit" is an artefact of the horizon (the method has no stability
// interval there, only slow growth), and horizon_dependent is true.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace solverlab {

struct StabilityRequest {
  std::string problem;
  std::vector<std::string> settings;
  std::string solver;
  double t_end = 0;
};

struct Stability {
  std::string solver;
  std::optional<double> max_stable_dt;      // at T; null when no dt searched was stable
  std::optional<double> max_stable_dt_4t;   // at 4T
  std::optional<double> omega_max;          // null when the problem does not know it
  std::optional<double> omega_max_dt;
  bool horizon_dependent = false;
  bool limit_above_search = false;  // stable even at dt_max: the true limit is larger
  double dt_max = 0;
  std::string criterion;
};

inline constexpr double stability_energy_bound = 1.0;
inline constexpr double stability_norm_factor = 1e6;
inline constexpr double stability_precision = 0.005;

void validate(const StabilityRequest& request);
Stability stability(const StabilityRequest& request);
std::string stability_json(const Stability& s);
// One run at dt over [0, t_end] under the criterion above.
bool is_stable(const StabilityRequest& request, double dt, double t_end);

}  // namespace solverlab
