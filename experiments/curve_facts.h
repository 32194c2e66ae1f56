// What a figure's curves show, said in words computed from the figure's own data, so a
// caption never states by hand which curves coincide or how far each one goes (
// "every quantitative sentence of a caption is generated from the figure's data").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "support/csv.h"

namespace solverlab {

// One drawn curve: its legend name and its points in drawing order.
struct Curve {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y); rows without a finite y are left out
};

// The curves of `table`, one per distinct value of `series` (first-seen order), x and y read
// from the named columns.
std::vector<Curve> curves_of(const CsvTable& table, const std::string& series, const std::string& x,
                             const std::string& y);

// Two curves coincide when they have the same x values and, at each, y values within
// `relative` of each other (|a - b| <= relative * max(|a|, |b|)): drawn, one hides the other.
bool curves_coincide(const Curve& a, const Curve& b, double relative);
constexpr double kCoincideTolerance = 0.02;  // 2 %: less than a line's width on these plots

// The groups of curves that coincide (each of two or more, in the curves' order; joined
// when one curve coincides with two others).
std::vector<std::vector<std::string>> coinciding_groups(const std::vector<Curve>& curves,
                                                        double relative = kCoincideTolerance);
// " Drawn on top of each other (within 2 % at every point): a and b; c, d and e." or "".
std::string coincidence_sentence(const std::vector<Curve>& curves, double relative = kCoincideTolerance);

// " Per curve, the smallest and largest value: a 1e-3 to 0.2; b ... ." (2 significant
// digits) or "" when no curve has a point; on a log axis it adds that values at or below 0
// are not drawn, when some are.
std::string range_sentence(const std::vector<Curve>& curves, bool logy);

}  // namespace solverlab
