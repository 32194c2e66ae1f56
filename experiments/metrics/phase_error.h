// Kepler's along-track (phase) error and the log-log slope of its growth, for the
// trajectories experiment's phase-error-kepler figure, apart so that
// tests/trajectories_experiment_test.cpp can check them against theory.
//
// The phase error at time t is the numerical moon's osculating mean longitude (argument of
// pericentre plus mean anomaly, computed from its position and velocity) minus the exact
// one, n t (n = sqrt(mu) for a = 1), both unwrapped (followed step by step, so whole turns
// count): how far ahead (+) or behind (-) along the orbit the moon is, as an angle advancing
// uniformly in time. The polar angle would not do: on an eccentric orbit it advances fast at
// pericentre and slowly at apocentre, so the same lag reads as different angles. It is
// sampled at whole orbits t_k = k T (T = 2 pi/sqrt(mu)).
// Theory (Hairer, Lubich & Wanner, "Geometric Numerical Integration", 2nd ed., I.2.3 and
// X.3, Theorem 3.1): on an integrable system a symplectic method of order p keeps a modified
// energy, so its frequencies are off by a constant O(h^p) and the phase error grows
// linearly in t; a non-symplectic method's energy drifts linearly, the period (T ~ a^{3/2},
// a = -mu/2E) drifts with it, and the phase error grows quadratically.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiments/simulation.h"

namespace solverlab {

struct PhasePoint {
  long orbit = 0;
  double t = 0;
  double error = 0;  // signed, radians
};

struct PhaseTrace {
  std::vector<PhasePoint> points;  // at about `samples` log-spaced whole orbits, up to a failure
  RunResult run;
};

// Runs `solver` (fixed-step) on `kepler` (softening 0) for `orbits` orbits of
// `steps_per_orbit` steps each and records the phase error at about `samples` orbits.
PhaseTrace kepler_phase_error(const Problem& kepler, const std::string& solver, int steps_per_orbit,
                              long orbits, int samples);

// Least-squares slope of log10 |y| against log10 x over the points with x >= from_x and
// y != 0 (NaN with fewer than two of them).
double loglog_slope(const std::vector<std::pair<double, double>>& points, double from_x);

}  // namespace solverlab
