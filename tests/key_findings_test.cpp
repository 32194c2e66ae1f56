// The report's key findings (reports/key_findings.h): each headline's sentence is computed
// from its table. Here the tables are made with known answers (a phase error exactly
// c t^2, an energy run that gains, a crossover at a known stiffness) and each sentence is
// checked against them, and against a table where the answer must flip; then the quick
// suite's report shows every headline whose figure it drew, on its first page.
#include <gtest/gtest.h>

#include <cmath>

#include "reports/key_findings.h"
#include "reports/math_text.h"
#include "support/format.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

CsvTable table(const std::string& name, const CsvRow& header, const std::vector<CsvRow>& rows) {
  CsvTable t;
  t.name = name;
  t.header = header;
  t.rows = rows;
  return t;
}

bool says(const std::optional<Headline>& h, const std::string& text) {
  return h && h->sentence.find(text) != std::string::npos;
}

TEST(KeyFindings, LogLogSlopeOfAPowerLawIsItsExponent) {
  std::vector<std::pair<double, double>> p;
  for (double t = 1; t <= 1000; t *= 2) p.push_back({t, 3e-4 * std::pow(t, 1.5)});
  ASSERT_TRUE(log_log_slope(p));
  EXPECT_NEAR(*log_log_slope(p), 1.5, 1e-12);
  EXPECT_FALSE(log_log_slope({{1, 1}}));
}

// |Δλ| = c t for a symplectic method and c t^2 otherwise (Hairer, Lubich & Wanner, X.3).
TEST(KeyFindings, PhaseHeadlineGivesEachSolversGrowth) {
  auto tables_with = [](double a, double b) {
    std::vector<CsvRow> rows;
    for (int orbit = 1; orbit <= 1000; orbit *= 10)
      for (const auto& [s, p] : {std::pair{"verlet", a}, std::pair{"midpoint", b}}) {
        const double t = 2 * M_PI * orbit;
        rows.push_back({s, "400", "0.01", std::to_string(orbit), format_number(t), format_number(-1e-6 * std::pow(t, p)), ""});
      }
    return Tables{{"phase-error-kepler", table("phase-error-kepler", {"solver", "steps_per_orbit", "dt", "orbit", "t", "phase_error", "failure"}, rows)}};
  };
  const auto h = phase_headline(tables_with(1, 2));
  EXPECT_TRUE(says(h, "verlet $t^{1.0}$ and midpoint $t^{2.0}$")) << (h ? h->sentence : "none");
  EXPECT_TRUE(says(h, "From orbit 100 to 1000"));
  EXPECT_TRUE(says(phase_headline(tables_with(2, 1)), "verlet $t^{2.0}$ and midpoint $t^{1.0}$"));
  EXPECT_FALSE(phase_headline({}));
}

TEST(KeyFindings, EnergyHeadlineSaysEachClassAndTheLargestError) {
  auto tables_with = [](const std::string& euler_class) {
    const CsvRow header = {"solver", "dt", "t_end", "energy_error", "last", "energy_class"};
    return Tables{{"energy-kepler", table("energy-kepler", header,
                                          {{"euler", "0.01", "100", "0.2", "0", ""},
                                           {"euler", "0.01", "100", "-0.5", "1", euler_class},
                                           {"velocity-verlet", "0.01", "100", "1e-3", "0", ""},
                                           {"velocity-verlet", "0.01", "100", "-2e-3", "1", "BOUNDED"}})}};
  };
  const auto h = energy_headline(tables_with("GAIN"));
  EXPECT_TRUE(says(h, "euler's energy error is GAIN and reaches 0.5 E_scale")) << (h ? h->sentence : "none");
  EXPECT_TRUE(says(h, "velocity-verlet's is BOUNDED and stays at most 0.002 E_scale"));
  EXPECT_TRUE(says(energy_headline(tables_with("LOSS")), "euler's energy error is LOSS"));
}

TEST(KeyFindings, StabilityHeadlineReadsTheRealAxisOfEachGrid) {
  // Euler's region is the disc |1 + z| <= 1: on the real axis stable from -2 to 0, so a grid
  // of step 0.5 from -3 to 0 is stable at -2, -1.5, ..., 0 and not at -2.5, -3. The flip: a
  // grid stable at every point reaches the edge, "the whole axis shown".
  auto grid = [](bool whole) {
    std::vector<CsvRow> rows;
    for (double re = -3; re <= 0; re += 0.5)
      rows.push_back({format_number(re), "0", whole || std::abs(1 + re) <= 1 ? "1" : "0"});
    rows.push_back({"-1", "0.5", "1"});  // off the axis: not read
    return Tables{{"stability-regions-euler", table("stability-regions-euler", {"re", "im", "stable"}, rows)}};
  };
  const auto h = stability_headline(grid(false));
  EXPECT_TRUE(says(h, "euler down to Re z = -2")) << (h ? h->sentence : "none");
  EXPECT_TRUE(says(h, "(grid step 0.5)")) << (h ? h->sentence : "none");
  const auto flipped = stability_headline(grid(true));
  EXPECT_TRUE(says(flipped, "euler on the whole axis shown (to Re z = -3)")) << (flipped ? flipped->sentence : "none");
}

TEST(KeyFindings, StiffnessHeadlineFindsTheCrossover) {
  auto tables_with = [](const std::string& implicit_cost_at_1e4) {
    const CsvRow header = {"value", "solver", "implicit", "met", "minimal", "rhs_evals"};
    return Tables{{"stiffness-rope-chain", table("stiffness-rope-chain", header,
                                                 {{"100", "rk4", "0", "1", "1", "100"},
                                                  {"100", "radau", "1", "1", "1", "500"},
                                                  {"10000", "rk4", "0", "1", "1", "1000"},
                                                  {"10000", "radau", "1", "1", "1", implicit_cost_at_1e4},
                                                  {"10000", "radau", "1", "0", "0", "10"}})}};  // missed: not counted
  };
  EXPECT_TRUE(says(stiffness_headline(tables_with("600")), "implicit is cheaper from stiffness 10000 on"));
  EXPECT_TRUE(says(stiffness_headline(tables_with("2000")), "implicit is never cheaper"));
}

TEST(KeyFindings, WorkPrecisionHeadlineRanksTheCheapestToTheFinestSharedError) {
  const CsvRow header = {"solver", "family", "kind", "error", "f_evals"};
  const Tables tables{{"work-precision-kepler", table("work-precision-kepler", header,
                                                      {{"rk4", "hand-written", "fixed", "1e-7", "900"},
                                                       {"rk4", "hand-written", "fixed", "1e-5", "400"},
                                                       {"rk3", "hand-written", "fixed", "5e-6", "1200"},
                                                       {"euler", "hand-written", "fixed", "0.5", "5000"},
                                                       {"odeint-rk4", "library", "fixed", "1e-9", "10"}})}};
  // 1e-5: rk4 and rk3 reach it (1e-6 and finer only rk4); the library's run is not hand-written.
  const auto h = work_precision_headline(tables);
  EXPECT_TRUE(says(h, "To reach error 1e-05")) << (h ? h->sentence : "none");
  EXPECT_TRUE(says(h, "rk4 400 and rk3 1200 f-evaluations; 1 of 3"));
}

TEST(KeyFindings, ErrataHeadlineCountsVerdictsAndNamesErrata) {
  const CsvRow header = {"id", "observed", "erratum"};
  const Tables tables{{"claims", table("claims", header,
                                       {{"a", "CONFIRMED", ""}, {"b", "REFUTED", "it loses"}, {"c", "CONFIRMED", ""}})}};
  const auto h = errata_headline(tables);
  EXPECT_TRUE(says(h, "Of the 3 claims")) << (h ? h->sentence : "none");
  EXPECT_TRUE(says(h, "2 CONFIRMED, 1 REFUTED; 1 carry an erratum (b)"));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->figures, std::vector<std::string>{"claim-b"});
}

// The quick suite's index opens with the headlines whose figures it drew, each sentence as
// key_findings() computes it from the report's own CSVs, each linking to its page.
TEST(SuiteReport, IndexOpensWithTheKeyFindings) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  Tables tables;
  for (const auto& e : experiment_registry())
    for (const auto& [name, t] : testing::tables_of(s.dir, e)) tables[name] = t;
  const auto headlines = key_findings(tables);
  EXPECT_GE(headlines.size(), 6u);
  const std::string index = testing::read_file(s.dir + "/index.html");
  const size_t findings = index.find("What this run shows"), how = index.find("How to read this");
  ASSERT_NE(findings, std::string::npos);
  EXPECT_LT(findings, how) << "the findings come first";
  for (const auto& h : headlines) {
    SCOPED_TRACE(h.title);
    EXPECT_NE(index.find("<p>" + html_text(h.sentence) + "</p>"), std::string::npos) << h.sentence;
    EXPECT_NE(index.find("href=\"" + h.experiment + ".html"), std::string::npos);
  }
  for (const char* term : {"E_scale", "GAIN / LOSS / BOUNDED", "ω_max·dt", "f-evaluations", "met", "scd", "truth error bar"})
    EXPECT_NE(index.find(std::string("<dt>") + term + "</dt>"), std::string::npos) << term;
}

}  // namespace
}  // namespace solverlab
