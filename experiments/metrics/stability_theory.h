// The stability limit that a method's theory gives on the linear scenes, set beside the
// measured one (experiments/metrics/stability.h) in the stability experiment's table and
// figures. Units are the measured ones: omega dt on harmonic (z = +-i omega h, the
// imaginary axis), |z| = h |lambda| on dahlquist (the ray z = s lambda/|lambda|, s > 0).
// Sources, each written from the method's update formula:
//   "R(z)": one-step methods with a closed form (stability_functions.h): the smallest
//     s > 0 at which |R(s d)| crosses 1 from below, as a root of the real polynomial
//     E(s) = |P(s d)|^2 - |Q(s d)|^2;
//   "rho - z sigma": linear multistep methods (those declaring rho and sigma in their
//     SolverProperties), the root condition of rho(zeta) - z sigma(zeta) (Hairer,
//     Norsett & Wanner I, III.3; ab2: zeta^2 - (1 + 3z/2) zeta + z/2);
//   "step matrix": on harmonic, the symplectic methods that declare the trace T(w h) of
//     their step matrix on x'' = -w^2 x: det 1, so stable iff |T| <= 2 (the Verlets and
//     symplectic Euler: T = 2 - (w h)^2, w h <= 2).
// Other scenes and methods: none.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/metrics/stability_functions.h"

namespace solverlab {

struct TheoryLimit {
  double value;  // infinity: stable on the whole ray (A-stable there)
  std::string source;
};

std::optional<TheoryLimit> theory_limit(const std::string& solver, const std::string& problem,
                                        const std::vector<std::string>& settings);

// The stability interval of R along z = s d (|d| = 1, s > 0), from the closed form:
// 0 when |R| > 1 just past the origin (the lowest non-zero coefficient of E is positive,
// e.g. euler on the imaginary axis, |R(iy)|^2 = 1 + y^2), infinity when |R| <= 1 on the
// whole ray, else the first root of E past which E > 0.
double ray_extent(const RationalFunction& r, Complex direction);

// The first s > 0 at which `stable(s)` fails, searched on a grid of 0.01 up to s = 8 and
// refined by bisection to 1e-12; 0 when it fails at the first grid point (no interval),
// infinity when it holds up to 8. (The multistep limits' search; the tests' expected
// limits run it on amplifications written from the update formulas.)
double first_failure(const std::function<bool(double s)>& stable);

}  // namespace solverlab
