// The words a caption computes from its figure's curves (experiments/curve_facts.h) and the
// one palette of every figure, on curves built here with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "experiments/case_helpers.h"
#include "experiments/curve_facts.h"
#include "reports/palette.h"
#include "solvers/registry.h"

namespace solverlab {
namespace {

Curve line(const std::string& name, double slope, double scale = 1) {
  Curve c{name, {}};
  for (int i = 1; i <= 5; ++i) c.points.emplace_back(0.1 * i, scale * slope * i);
  return c;
}

TEST(CurveFacts, CurvesWithinTheToleranceAtEveryPointCoincide) {
  EXPECT_TRUE(curves_coincide(line("a", 1), line("b", 1, 1.01), 0.02));
  EXPECT_FALSE(curves_coincide(line("a", 1), line("b", 1, 1.03), 0.02));  // 3 % apart: seen apart
  Curve one_off = line("c", 1);
  one_off.points[2].second *= 1.5;  // one point apart is enough to be seen
  EXPECT_FALSE(curves_coincide(line("a", 1), one_off, 0.02));
  Curve shorter = line("d", 1);
  shorter.points.pop_back();  // a run that stopped early is not hidden under a full one
  EXPECT_FALSE(curves_coincide(line("a", 1), shorter, 0.02));
}

TEST(CurveFacts, GroupsJoinCurvesThatCoincideThroughAThird) {
  // a ~ b (1.5 %) and b ~ c (1.5 %) though a and c are 3 % apart: one pile on the plot.
  const std::vector<Curve> curves = {line("a", 1), line("x", 5), line("b", 1, 1.015), line("c", 1, 1.03),
                                     line("y", 9), line("z", 9)};
  const auto groups = coinciding_groups(curves, 0.02);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(groups[1], (std::vector<std::string>{"y", "z"}));
  EXPECT_EQ(coincidence_sentence(curves, 0.02),
            " Drawn on top of each other (within 2 % at every point): a, b and c; y and z.");
  EXPECT_EQ(coincidence_sentence({line("a", 1), line("b", 2)}, 0.02), "");
}

TEST(CurveFacts, RangesAreEachCurvesSmallestAndLargestValue) {
  EXPECT_EQ(range_sentence({line("a", 1), line("b", -2)}, false),
            " Per curve, the smallest and largest value: a 1 to 5; b -10 to -2.");
  EXPECT_NE(range_sentence({line("b", -2)}, true).find("not on the log axis"), std::string::npos);
  EXPECT_EQ(range_sentence({Curve{"empty", {}}}, false), "");
}

// WCAG 2 relative luminance and contrast ratio against white, from the sRGB hex colour.
double contrast_on_white(const std::string& hex) {
  double l = 0;
  const double weight[] = {0.2126, 0.7152, 0.0722};
  for (int k = 0; k < 3; ++k) {
    const double c = std::stoi(hex.substr(size_t(1 + 2 * k), 2), nullptr, 16) / 255.0;
    l += weight[k] * (c <= 0.03928 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return 1.05 / (l + 0.05);
}

TEST(Palette, EveryColourStandsOutOnWhite) {
  EXPECT_LT(contrast_on_white("#DDCC77"), 2);  // the old sand yellow, nearly invisible: the rule must catch it
  EXPECT_GT(contrast_on_white("#000000"), 20);
  for (const auto& colour : palette_colours()) EXPECT_GE(contrast_on_white(colour), 2) << colour;
}

TEST(Palette, NoTwoSlotsShareColourAndPoint) {
  std::set<std::pair<std::string, int>> seen;
  for (size_t slot = 0; slot < 3 * palette_colours().size(); ++slot)
    EXPECT_TRUE(seen.insert({palette_slot(slot).colour, palette_slot(slot).point}).second) << slot;
}

}  // namespace
}  // namespace solverlab
