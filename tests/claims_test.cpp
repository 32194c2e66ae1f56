// The claims machinery (experiments/claims/): each decision helper on a case whose answer
// is known from theory, the registry, the report's JSON keys, the exit code on a
// deliberately mismatched expectation, and `solverlab claims` itself (the CI run).
#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>

#include <cmath>
#include <complex>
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

// A sweep's verdict: unanimous cases give their verdict, a split gives DEPENDS, and one
// undecided case leaves the whole undecided (it must not be outvoted).
TEST(ClaimHelpers, CombineCases) {
  using V = Verdict;
  auto make = [](std::vector<V> vs) {
    std::vector<ClaimCase> cs;
    for (V v : vs) cs.push_back({"c" + std::to_string(cs.size()), "x", 0, v});
    return cs;
  };
  EXPECT_EQ(combine_cases(make({V::confirmed, V::confirmed})), V::confirmed);
  EXPECT_EQ(combine_cases(make({V::refuted, V::refuted})), V::refuted);
  EXPECT_EQ(combine_cases(make({V::confirmed, V::refuted})), V::depends);
  EXPECT_EQ(combine_cases(make({V::confirmed, V::not_decided})), V::not_decided);
  EXPECT_EQ(combine_cases({}), V::not_decided);
  EXPECT_EQ(cases_with(make({V::confirmed, V::refuted, V::confirmed}), V::confirmed), "c0 and c2");
  EXPECT_EQ(everywhere(make({V::confirmed, V::refuted})), V::refuted);  // one failure refutes
  EXPECT_EQ(everywhere(make({V::confirmed, V::confirmed})), V::confirmed);
  EXPECT_EQ(everywhere(make({V::confirmed, V::not_decided})), V::not_decided);
  // The slide's modal words: "can" holds on one case, "often" on most.
  EXPECT_EQ(somewhere(make({V::refuted, V::confirmed, V::refuted})), V::confirmed);
  EXPECT_EQ(somewhere(make({V::refuted, V::refuted})), V::refuted);
  EXPECT_EQ(somewhere(make({V::refuted, V::not_decided})), V::not_decided);
  EXPECT_EQ(mostly(make({V::confirmed, V::confirmed, V::refuted})), V::confirmed);
  EXPECT_EQ(mostly(make({V::confirmed, V::refuted})), V::refuted);  // half is not most
  EXPECT_EQ(mostly(make({V::confirmed, V::not_decided, V::refuted})), V::not_decided);
}

// Substitution reaches solvers by full spec or by name, and leaves the others alone.
TEST(ClaimHelpers, ContextSubstitutesByNameOrSpec) {
  ClaimContext ctx;
  ctx.substitutions = {{"backwind-euler", "rk4"}, {"euler", "midpoint"}};
  EXPECT_EQ(ctx.solver("backwind-euler:iterations=5"), "rk4");
  EXPECT_EQ(ctx.solver("euler"), "midpoint");
  EXPECT_EQ(ctx.solver("implicit-euler"), "implicit-euler");
  EXPECT_NE(ClaimContext{}.key(), ctx.key());  // the cache tells them apart
}

// The iterative backwind method on the oscillator is the linear map R_k(i h),
// R_0 = 1 + z, R_{k+1} = 1/2 + (1 + z) R_k / 2: from x0 = 1, v0 = 0 its error at T is
// R_k^N - e^(i T) (x: real part, v: minus the imaginary part). The measured global error
// (max norm) is that, and it decides where backwind-first-iteration's error stops
// growing with k: monotone at omega h = 0.2, not at 0.5.
TEST(ClaimHelpers, BackwindErrorsAreTheStabilityFunctionsPower) {
  auto theory = [](double h, int k) {
    const std::complex<double> z(0, h);
    std::complex<double> r = 1.0 + z;
    for (int i = 0; i < k; ++i) r = 0.5 + (1.0 + z) * r / 2.0;
    const std::complex<double> d = std::pow(r, std::lround(10 / h)) - std::exp(std::complex<double>(0, 10));
    return std::max(std::abs(d.real()), std::abs(d.imag()));
  };
  for (double h : {0.2, 0.5})
    for (int k : {1, 2, 5, 10})
      EXPECT_NEAR(global_error("harmonic", {}, "backwind-euler:iterations=" + std::to_string(k), h, 10),
                  theory(h, k), 1e-9) << h << " " << k;
  EXPECT_LT(theory(0.2, 5), theory(0.2, 10));
  EXPECT_GT(theory(0.5, 5), theory(0.5, 10));
}

TEST(ClaimRegistry, EveryIssueClaimIsRegisteredOnce) {
  const std::vector<std::string> ids = {
      "euler-adds-energy", "euler-tiny-steps", "midpoint-gains-energy", "implicit-loses-energy",
      "backwind-first-iteration", "backwind-midpoint-order", "verlet-ghost-friction",
      "verlet-symmetry-order", "velocity-verlet-bounces", "position-verlet-bounces", "verlet-start",
      "ab2-order", "runge-kutta-orders", "euler-blows-up", "velocity-sign-test",
      "backwind-summary-sign", "inverse-mass-faster",
      // the second batch of the notes' claims
      "verlet-velocity-estimate", "backwind-more-stable", "verlet-stiff-systems", "euler-momentum",
      "implicit-larger-steps", "smaller-steps-fix-blowups", "velocity-scaling-fixes-blowups",
      "verlet-game-winner", "energy-formulas"};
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

// Decide over the range: every claim's verdict is combined from a sweep of at
// least six cases (the timing claim's cases are benchmark pairs: RealBenchmarkFileIsDecided).
TEST(ClaimRegistry, EveryClaimDecidesFromAtLeastSixCases) {
  for (const auto& c : claim_registry()) {
    if (c.timing) continue;
    EXPECT_GE(cached_observation(c, {}).cases.size(), 6u) << c.id;
  }
}

// Every quote is the notes' own words (emphasis markup aside): found in the notes. The
// notes are the course's, not part of this repository: give their path (the slides as
// text) in SOLVERLAB_COURSE_NOTES to run this check.
TEST(ClaimRegistry, QuotesAreFromTheNotes) {
  const char* path = std::getenv("SOLVERLAB_COURSE_NOTES");
  if (!path || !*path)
    GTEST_SKIP() << "SKIPPED: set SOLVERLAB_COURSE_NOTES to the course notes (slides as text) to "
                    "check every claim's quote against them";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "SOLVERLAB_COURSE_NOTES='" << path << "' cannot be read";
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
      for (char ch : part) if (ch != ' ' && ch != '*') loose += ch;  // '*' is dropped from both sides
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
  for (const char* key : {"id", "slide", "quote", "scope", "statement", "expected", "verdict", "observed", "beyond",
                          "teacher_sentence", "evidence", "cases"})
    EXPECT_NE(json.find(std::string("\"").append(key).append("\":")), std::string::npos) << key;
  EXPECT_NE(json.find("\"euler-tiny-steps\""), std::string::npos);
}

// A Google Benchmark JSON file as solverlab_bench writes it: a context preamble, then per
// benchmark one row per repetition and the aggregates (which the claim must ignore).
static std::string bench_json(const std::vector<std::pair<std::string, std::vector<double>>>& runs) {
  std::string s = "{\n  \"context\": {\"date\": \"x\", \"num_cpus\": 2, \"caches\": [{\"type\": \"Data\", \"size\": 32768}],"
                  " \"library_build_type\": \"release\"},\n  \"benchmarks\": [";
  bool first = true;
  for (const auto& [name, times] : runs) {
    for (size_t i = 0; i < times.size(); ++i) {
      s += std::string(first ? "" : ",") + "\n    {\"name\": \"" + name + "\", \"run_name\": \"" + name +
           "\", \"run_type\": \"iteration\", \"repetitions\": " + std::to_string(times.size()) +
           ", \"repetition_index\": " + std::to_string(i) + ", \"iterations\": 1000, \"real_time\": " +
           std::to_string(times[i]) + ", \"cpu_time\": " + std::to_string(times[i]) + ", \"time_unit\": \"us\"}";
      first = false;
    }
    // An aggregate far off: it must not count.
    s += ",\n    {\"name\": \"" + name + "_median\", \"run_name\": \"" + name +
         "\", \"run_type\": \"aggregate\", \"aggregate_name\": \"median\", \"real_time\": 1e9, \"cpu_time\": 1e9, \"time_unit\": \"us\"}";
  }
  return s + "\n  ]\n}\n";
}

// The timing claim: medians over repetitions, paired by size, with a 3 % margin.
TEST(ClaimsReport, BenchResultsDecideTheTimingClaim) {
  const std::string path = ::testing::TempDir() + "claims_bench_" + std::to_string(::getpid()) + ".json";
  ClaimContext context;
  context.bench_results = path;
  const Claim& claim = find_claim("inverse-mass-faster");
  const std::string m = "inverse-mass/mass/-/rope-chain/", i = "inverse-mass/inverse/-/rope-chain/";
  // Medians 10 and 8 (an outlier in each arm is what a median is for): ratio 0.8 < 0.97.
  std::ofstream(path) << bench_json({{m + "10", {10, 9, 10, 11, 50}}, {i + "10", {8, 1, 8, 8, 9}},
                                     {m + "100", {100, 100, 100}}, {i + "100", {80, 80, 80}}});
  Observation o = claim.decide(context);
  EXPECT_EQ(o.verdict, Verdict::confirmed) << o.detail;
  ASSERT_EQ(o.cases.size(), 2u);
  EXPECT_NEAR(o.cases[0].value, 0.8, 1e-9);
  // Inside the margin (ratio 0.98) is not measurably faster: REFUTED; so is slower.
  std::ofstream(path) << bench_json({{m + "10", {100, 100, 100}}, {i + "10", {98, 98, 98}}});
  EXPECT_EQ(claim.decide(context).verdict, Verdict::refuted);
  std::ofstream(path) << bench_json({{m + "10", {100, 100, 100}}, {i + "10", {96, 96, 96}},
                                     {m + "100", {100, 100, 100}}, {i + "100", {120, 120, 120}}});
  o = claim.decide(context);
  EXPECT_EQ(o.verdict, Verdict::depends);  // faster at 10 (0.96), slower at 100
  // Two repetitions are too few to take a median from.
  std::ofstream(path) << bench_json({{m + "10", {100, 100}}, {i + "10", {50, 50}}});
  EXPECT_EQ(claim.decide(context).verdict, Verdict::not_decided);
  std::ofstream(path) << "name,iterations,real_time\n\"x\",1,2\n";  // CSV is not the format
  EXPECT_THROW(claim.decide(context), UsageError);
  std::remove(path.c_str());
}

// A real solverlab_bench output (tests/data/inverse_mass_bench.json, written 2026-12-16 on
// this project's 2-core AMD EPYC by `scripts/bench.sh out/bench-im/b.csv
// --benchmark_filter='inverse-mass/'`: context preamble, six rope sizes, 5 repetitions and
// the aggregates) is read and decided, whatever the verdict on the machine that wrote it
// (there: CONFIRMED, median ratios 0.69 to 0.75), from all six pairs.
TEST(ClaimsReport, RealBenchmarkFileIsDecided) {
  // The source tree: from this file's path as compiled (relative to the test's working
  // directory under ctest) or, run from elsewhere, from the binary's (build/release/solverlab).
  std::string dir = __FILE__;
  dir.erase(dir.rfind('/'));
  if (!std::ifstream(dir + "/data/inverse_mass_bench.json")) {
    dir = SOLVERLAB_BINARY;
    for (int i = 0; i < 3; ++i) dir.erase(dir.rfind('/'));
    dir += "/tests";
  }
  ClaimContext context;
  context.bench_results = dir + "/data/inverse_mass_bench.json";
  const Observation o = find_claim("inverse-mass-faster").decide(context);
  EXPECT_NE(o.verdict, Verdict::not_decided) << o.detail;
  EXPECT_GE(o.cases.size(), 6u);
  for (const auto& k : o.cases) EXPECT_NE(k.settings.find("(5 repetitions)"), std::string::npos) << k.settings;
}

// The CI run: every claim as expected within the budget, and bad input is exit 2.
TEST(ClaimsCli, EveryClaimHoldsAsExpected) {
  const auto r = testing::run_cli("claims --format json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\"backwind-summary-sign\""), std::string::npos);
  // The swept claims give their cases (velocity-sign-test: 6 heights x 7 step sizes).
  EXPECT_NE(r.out.find("{\"settings\":\"height=0.5 dt=0.002\",\"measure\":\"bounces without the test\""),
            std::string::npos);
  EXPECT_EQ(testing::run_cli("claims --only no-such-claim").exit_code, 2);
  EXPECT_EQ(testing::run_cli("claims --format xml").exit_code, 2);
  const auto md = testing::run_cli("claims --only euler-tiny-steps --format markdown");
  EXPECT_EQ(md.exit_code, 0);
  EXPECT_NE(md.out.find("| euler-tiny-steps |"), std::string::npos);
}

}  // namespace
}  // namespace solverlab
