// The claims machinery (experiments/claims/): each decision helper on a case whose answer
// is known from theory, the registry, the report's JSON keys, the exit code on a
// deliberately mismatched expectation, and `solverlab claims` itself (the CI run).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "experiments/claims/claim_helpers.h"
#include "experiments/claims/claims_report.h"
#include "tests/cli_helpers.h"
#include "support/errors.h"

namespace solverlab {
namespace {

// Euler on x'' = -w^2 x: E_{n+1} = (1 + w^2 h^2) E_n exactly; backward Euler divides by it.
TEST(ClaimHelpers, EnergyFactorIsTheOscillatorsTheory) {
  const double w = 2, h = 0.05, theory = 1 + w * w * h * h;
  EXPECT_NEAR(energy_factor_per_step("harmonic", {"omega=2"}, "euler", h, 5), theory, 1e-12);
  EXPECT_NEAR(energy_factor_per_step("harmonic", {"omega=2"}, "implicit-euler", h, 5), 1 / theory, 1e-10);
}

// Midpoint on the oscillator: E_N = (1 + (w h)^4/4)^N E_0, a gain (the sign the claims read).
TEST(ClaimHelpers, EnergyGrowthHasTheRightSignAndSize) {
  const double h = 0.1, n = 200;
  const double theory = std::pow(1 + std::pow(h, 4) / 4, n) - 1;
  EXPECT_NEAR(energy_growth("harmonic", {}, "midpoint", h, h * n), theory, 1e-9 * theory + 1e-13);
  EXPECT_LT(energy_growth("harmonic", {}, "implicit-euler", h, h * n), 0);
}

// energy_drift on synthetic traces: a linear loss of 1 over the run has trend -0.9 (the
// last tenth's mean minus the first's) below minus its in-tenth spread; a pure
// oscillation has no trend and its full swing as amplitude.
TEST(ClaimHelpers, EnergyDriftSeparatesLossFromOscillation) {
  EnergySeries loss, wave;
  for (int i = 0; i < 1000; ++i) {
    loss.t.push_back(i), loss.rel.push_back(-i / 999.0);
    wave.t.push_back(i), wave.rel.push_back(1e-3 * std::sin(2 * M_PI * i / 20.0));
  }
  const EnergyDrift dl = energy_drift(loss), dw = energy_drift(wave);
  EXPECT_NEAR(dl.trend, -900.0 / 999.0, 1e-12);
  EXPECT_LT(dl.trend, -dl.amplitude);  // drag-like
  EXPECT_NEAR(dw.trend, 0, 1e-12);
  EXPECT_NEAR(dw.amplitude, 2e-3, 1e-5);
  EXPECT_GT(dw.trend, -dw.amplitude);  // bounded, not drag
}

// Orders from theory: Euler 1, RK4 4 (the fitted slope, two-sided).
TEST(ClaimHelpers, FittedOrderMatchesTheory) {
  EXPECT_NEAR(fitted_order("harmonic", {}, "euler", log_space(1e-4, 1e-2, 5), 10).order, 1, 0.05);
  EXPECT_NEAR(fitted_order("harmonic", {}, "rk4", log_space(1e-2, 1e-1, 5), 10).order, 4, 0.1);
}

// The backwind correction shrinks the distance to backward Euler by |1 + z|/2, z = i h.
TEST(ClaimHelpers, BackwindContractionIsHalfOfOnePlusZ) {
  for (double h : {0.5, 1.0, 1.5, 2.0}) EXPECT_NEAR(backwind_contraction(h), std::sqrt(1 + h * h) / 2, 1e-6);
}

// A ball dropped from 1 m with e = 0.8: first impact at sqrt(2/g), apex e^2 = 0.64 m.
TEST(ClaimHelpers, BounceRecordOfAnExactBounce) {
  auto p = make_problem("bouncing-ball", {"vx0=0"});
  const BounceRecord b = bounce_record(*p, "velocity-verlet", 1e-4, 1.0);
  EXPECT_EQ(b.floor_contacts, 1);
  EXPECT_NEAR(b.first_contact_time, std::sqrt(2 / 9.81), 2e-4);
  EXPECT_NEAR(b.apex_after_first, 0.64, 0.64 * 0.005);
}

TEST(ClaimRegistry, EveryIssueClaimIsRegisteredOnce) {
  const std::vector<std::string> ids = {
      "euler-adds-energy", "euler-tiny-steps", "midpoint-gains-energy", "implicit-loses-energy",
      "backwind-first-iteration", "backwind-midpoint-order", "verlet-ghost-friction",
      "verlet-symmetry-order", "velocity-verlet-bounces", "position-verlet-bounces", "verlet-start",
      "ab2-order", "runge-kutta-orders", "euler-blows-up", "velocity-sign-test",
      "backwind-summary-sign", "inverse-mass-faster"};
  for (const auto& id : ids) EXPECT_EQ(find_claim(id).id, id);
  std::set<std::string> seen;
  for (const auto& c : claim_registry()) {
    EXPECT_TRUE(seen.insert(c.id).second) << c.id;
    EXPECT_FALSE(c.slide.empty() || c.quote.empty() || c.statement.empty() || c.reasoning.empty()) << c.id;
    if (c.expected == Verdict::depends) {
      EXPECT_FALSE(c.condition.empty()) << c.id;
    }
  }
  EXPECT_THROW(find_claim("no-such-claim"), UsageError);
}

// Every quote is the notes' own words (emphasis markup aside): found in the notes.
TEST(ClaimRegistry, QuotesAreFromTheNotes) {
  std::string source = __FILE__;  // .../tests/claims_test.cpp
  source.erase(source.rfind("/tests/"));
  std::ifstream in(source + "/../shared/course/particle-systems-notes.txt");
  if (!in) GTEST_SKIP() << "course notes not found next to the source tree";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string notes;
  for (char ch : ss.str()) if (ch != '*' && ch != '\n') notes += ch;  // unwrap, drop emphasis
  for (const auto& c : claim_registry()) {
    EXPECT_NE(notes.find(c.slide), std::string::npos) << c.id << " slide: " << c.slide;
    size_t start = 0;  // quotes joined by " … " are several fragments
    while (start < c.quote.size()) {
      auto end = c.quote.find(" … ", start);
      const std::string part = c.quote.substr(start, end - start);
      std::string loose;  // line breaks in the notes became nothing: compare without spaces
      for (char ch : part) if (ch != ' ') loose += ch;
      std::string notes_loose;
      for (char ch : notes) if (ch != ' ') notes_loose += ch;
      EXPECT_NE(notes_loose.find(loose), std::string::npos) << c.id << " quote: " << part;
      if (end == std::string::npos) break;
      start = end + std::string(" … ").size();
    }
  }
}

// A claim with a flipped expectation must fail the run; a timing claim left undecided not.
TEST(ClaimsReport, MismatchedExpectationFails) {
  Claim c = find_claim("euler-tiny-steps");
  const auto ok = run_claims({&c}, {});
  EXPECT_EQ(claims_exit_code(ok), 0);
  Claim flipped = c;
  flipped.id = "euler-tiny-steps-flipped";
  flipped.expected = Verdict::refuted;
  const std::vector<ClaimResult> bad = {{&flipped, flipped.decide({})}};
  EXPECT_EQ(claims_exit_code(bad), 1);
  EXPECT_NE(claims_text(bad).find("FAIL"), std::string::npos);
  const Claim& timing = find_claim("inverse-mass-faster");
  EXPECT_EQ(claims_exit_code(run_claims({&timing}, {})), 0);
  Claim untimed = timing;
  untimed.timing = false;  // NOT DECIDED is a failure for any other claim
  EXPECT_EQ(claims_exit_code({{&untimed, untimed.decide({})}}), 1);
}

TEST(ClaimsReport, JsonHasTheRequiredKeys) {
  const auto results = run_claims({&find_claim("euler-tiny-steps")}, {});
  const std::string json = claims_json(results);
  EXPECT_EQ(json.front(), '[');
  EXPECT_EQ(json.back(), ']');
  for (const char* key : {"id", "slide", "quote", "statement", "expected", "observed", "evidence"})
    EXPECT_NE(json.find(std::string("\"").append(key).append("\":")), std::string::npos) << key;
  EXPECT_NE(json.find("\"euler-tiny-steps\""), std::string::npos);
}

// The timing claim reads Google Benchmark CSV: pairs by name, InverseMass against Mass.
TEST(ClaimsReport, BenchResultsDecideTheTimingClaim) {
  const std::string path = ::testing::TempDir() + "claims_bench_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(path) << "name,iterations,real_time,cpu_time,time_unit,bytes_per_second,items_per_second,"
                         "label,error_occurred,error_message\n"
                         "\"BM_RopeChainF_Mass/16\",1000,200,200,ns,,,,,\n"
                         "\"BM_RopeChainF_InverseMass/16\",1000,150,150,ns,,,,,\n"
                         "\"BM_RopeChainF_Mass/256\",100,4,4,us,,,,,\n"
                         "\"BM_RopeChainF_InverseMass/256\",100,3000,3000,ns,,,,,\n";
  ClaimContext context;
  context.bench_results = path;
  const Observation o = find_claim("inverse-mass-faster").decide(context);
  EXPECT_EQ(o.verdict, Verdict::confirmed);  // ratios 0.75 and 0.75
  ASSERT_GE(o.evidence.size(), 3u);
  EXPECT_NEAR(o.evidence.back().value, 0.75, 1e-12);
  std::ofstream(path) << "name,iterations,real_time,cpu_time,time_unit\n"
                         "\"BM_X_Mass/8\",1,100,100,ns\n\"BM_X_InverseMass/8\",1,120,120,ns\n";
  EXPECT_EQ(find_claim("inverse-mass-faster").decide(context).verdict, Verdict::refuted);
  std::remove(path.c_str());
}

// The CI run: every claim as expected within the budget, and bad input is exit 2.
TEST(ClaimsCli, EveryClaimHoldsAsExpected) {
  const auto r = testing::run_cli("claims --format json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"backwind-summary-sign\""), std::string::npos);
  EXPECT_EQ(testing::run_cli("claims --only no-such-claim").exit_code, 2);
  EXPECT_EQ(testing::run_cli("claims --format xml").exit_code, 2);
  const auto md = testing::run_cli("claims --only euler-tiny-steps --format markdown");
  EXPECT_EQ(md.exit_code, 0);
  EXPECT_NE(md.out.find("| euler-tiny-steps |"), std::string::npos);
}

}  // namespace
}  // namespace solverlab
