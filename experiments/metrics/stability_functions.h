// Stability functions R(z) = P(z)/Q(z) of the one-step solvers, as each solver declares
// it from its update formula (SolverProperties::stability_function, in the solver's own
// file), and the curve |R(z)| = 1 computed from them
// by the boundary-locus method: for each theta in [0, 2 pi) the points of the curve with
// R(z) = e^(i theta) are the roots of P(z) - e^(i theta) Q(z). Used by the stability-regions
// and backwind-iterations experiments as the analytic overlay on what they MEASURE from
// the code (one_step_factor below), and tested against it both ways.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "solvers/stability_function.h"
#include "support/csv.h"

namespace solverlab {

// R(z) of a solver spec ("rk4", "backwind-euler:iterations=3", ...), when the solver
// declares one (SolverProperties::stability_function) for its options; nullopt otherwise
// (a solver that declares none still gets its measured map, without an analytic overlay).
std::optional<RationalFunction> known_stability_function(const std::string& spec);

// Points z with |R(z)| = 1: for `thetas` equally spaced theta, every finite root of
// P - e^(i theta) Q, polished by Newton's method. Points outside the box are dropped.
struct Box {
  double re_min, re_max, im_min, im_max;
  bool contains(Complex z) const {
    return z.real() >= re_min && z.real() <= re_max && z.imag() >= im_min && z.imag() <= im_max;
  }
};
std::vector<Complex> unit_modulus_curve(const RationalFunction& r, int thetas, const Box& box);

// The map the stability-regions experiment draws (experiments/stability_regions_experiment.cpp)
// and `solverlab check --out` draws on a solver's card: one step of the code (one_step_factor)
// at every point of a grid of `spacing` over this box, tall enough for GSL's rk4, whose two
// half steps reach Im z = +-4 sqrt 2. Rows in scan order (re fastest, then im: what an image
// plot reads as a grid) under stability_map_header(): re, im, abs_R,
// log10_abs_R_clipped (to [-2, 2]), stable (|R| <= 1 + 1e-12; a failed step is unstable),
// analytic_stable (the same test on the declared R(z); NA when none is declared).
inline constexpr Box stability_map_box{-6, 2, -6, 6};
const CsvRow& stability_map_header();
std::vector<CsvRow> stability_map_rows(const std::string& spec, double spacing);
// The declared boundary |R(z)| = 1 over that box: rows (solver, re, im) of
// unit_modulus_curve at 720 values of theta; none when `spec` declares no R(z).
std::vector<CsvRow> declared_boundary_rows(const std::string& solver, const std::string& spec);

// R(z) measured from the code: one step of the solver on dahlquist (lambda = z, y0 = 1)
// with h = 1 gives y1 = R(z). nullopt when the step fails (a Newton solve near a pole) or
// is not finite.
std::optional<Complex> one_step_factor(const std::string& spec, Complex z);

// The solvers whose one step on dahlquist is R(z): one-step, fixed-step, not mechanical.
std::vector<std::string> one_step_solvers();

// The largest r such that |R(s d)| <= 1 + 1e-12 (1 + 1e-15 at the first point) at every s
// on a grid of spacing `resolution`
// in (0, r] along the direction d (|d| = 1): the stability interval that starts at the
// origin, refined by bisection to 1e-6 between the last stable and the first unstable grid
// point. 0 when the first grid point is already unstable; r_max when nothing up to r_max is.
double stability_extent(const std::string& spec, Complex direction, double r_max,
                        double resolution = 0.01);

}  // namespace solverlab
