#include "experiments/metrics/phase_error.h"

#include <cmath>
#include <numbers>

#include "experiments/metrics/energy_trace.h"
#include "solvers/registry.h"
#include "support/line_fit.h"

namespace solverlab {

namespace {

// The osculating mean longitude of a planar Kepler state (mu, a = semi-major axis): the
// argument of pericentre plus the mean anomaly M = E - e sin E, which the exact motion
// advances uniformly, by n t (Murray & Dermott, "Solar System Dynamics", 2.5 and 2.8).
double mean_longitude(const State& s, double mu) {
  const double x = s[0], y = s[1], vx = s[2], vy = s[3];
  const double r = std::hypot(x, y), v2 = vx * vx + vy * vy, rv = x * vx + y * vy;
  const double a = 1 / (2 / r - v2 / mu);
  const double ex = ((v2 - mu / r) * x - rv * vx) / mu, ey = ((v2 - mu / r) * y - rv * vy) / mu;
  const double e = std::hypot(ex, ey);
  const double E = std::atan2(rv / std::sqrt(mu * a), 1 - r / a);  // e sin E, e cos E
  return std::atan2(ey, ex) + E - e * std::sin(E);
}

}  // namespace

PhaseTrace kepler_phase_error(const Problem& kepler, const std::string& spec, int steps_per_orbit,
                              long orbits, int samples) {
  constexpr double two_pi = 2 * std::numbers::pi;
  const double period = kepler.period()->value, mu = kepler.parameters().get("mu");
  auto solver = make_solver(spec);
  check_fits(*solver, kepler);
  RunOptions options;
  options.dt = period / steps_per_orbit;
  options.t_end = double(orbits) * period;
  options.max_rel_energy_error = 1e6;  // a blow-up, as the energy experiment decides it
  const std::vector<long> sampled = log_spaced_steps(orbits, samples);
  PhaseTrace trace;
  size_t next = 0;
  double longitude = 0, previous = 0;  // unwrapped and raw; the moon starts at pericentre, M = 0
  trace.run = simulate(kepler, *solver, options, [&](long step, double t, const State& s) {
    const double raw = mean_longitude(s, mu);
    longitude += std::remainder(raw - previous, two_pi);  // a step advances it by far less than pi
    previous = raw;
    if (next >= sampled.size() || step != sampled[next] * steps_per_orbit) return;
    trace.points.push_back({sampled[next], t, longitude - two_pi * t / period});  // exact: n t
    ++next;
  });
  return trace;
}

double loglog_slope(const std::vector<std::pair<double, double>>& points, double from_x) {
  LineFit fit;
  for (const auto& [x, y] : points)
    if (x >= from_x && x > 0 && y != 0 && std::isfinite(y)) fit.add(std::log10(x), std::log10(std::abs(y)));
  return fit.count() >= 2 ? fit.slope() : NAN;
}

}  // namespace solverlab
