// The notes' formulas on the report's pages (reports/math_text.h): TeX between dollar signs
// becomes HTML sub/superscripts and Unicode, or plain text in markdown; no dollar, backslash
// or brace of the TeX is left. The expected texts are the formulas as a person writes them.
#include <gtest/gtest.h>

#include "reports/math_text.h"

namespace solverlab {
namespace {

TEST(MathText, SubscriptsSuperscriptsAndTextInHtmlAndPlain) {
  const std::string tex = "local error $s_{\\text{Err}} = s_1 - s_3^{(0)}$ here";
  EXPECT_EQ(plain_text(tex), "local error s_Err = s_1 - s_3^(0) here");
  EXPECT_EQ(html_text(tex),
            "local error <span class=\"math\">s<sub>Err</sub> = s<sub>1</sub> - s<sub>3</sub><sup>(0)</sup></span> here");
}

TEST(MathText, FractionsBoldSymbolsAndDots) {
  const std::string energy = "$E = \\frac{1}{2}(m ||\\mathbf{v}||)^2$";
  EXPECT_EQ(plain_text(energy), "E = 1/2(m ||v||)^2");
  EXPECT_EQ(html_text(energy), "<span class=\"math\">E = ½(m ||<b>v</b>||)<sup>2</sup></span>");
  EXPECT_EQ(plain_text("$\\frac{dm}{dt} \\rightarrow \\infty$"), "dm/dt → ∞");
  EXPECT_EQ(plain_text("$\\frac{a+b}{2}$"), "(a+b)/2");
  EXPECT_EQ(plain_text("$$s2_{\\text{euler}} = s1 + h*s1\\dot{}$$"), "s2_euler = s1 + h*s1\u0307");
}

TEST(MathText, TextOutsideDollarsIsEscapedOnlyAndALoneDollarIsDropped) {
  EXPECT_EQ(html_text("a < b & c"), "a &lt; b &amp; c");
  EXPECT_EQ(plain_text("costs 5 $ only"), "costs 5  only");
  EXPECT_EQ(plain_text("no TeX here"), "no TeX here");
  // An unknown control word shows its name, never the backslash.
  EXPECT_EQ(plain_text("$\\foo{x}$"), "foox");
}

}  // namespace
}  // namespace solverlab
