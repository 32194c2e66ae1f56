// Counterexamples: every claim's decision rerun with one of its solvers
// replaced by one that, by theory, breaks the claim. The observed verdict must differ
// from the expected one, so no decide function can be a constant or a threshold loose
// enough to pass anything. Each row says why the replacement must flip the verdict.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "experiments/claims/claims_report.h"
#include "tests/claim_flips.h"
#include "tests/cli_helpers.h"

namespace solverlab {
namespace {

struct Counterexample {
  const char* id;
  const char* from;
  const char* to;
  const char* why;
};

const Counterexample kCounterexamples[] = {
    {"euler-adds-energy", "euler", "implicit-euler", "backward Euler divides E by 1 + (wh)^2: a loss"},
    {"euler-tiny-steps", "euler", "midpoint", "second order: 10x work buys 100x less error"},
    {"midpoint-gains-energy", "midpoint", "rk4", "|R_rk4(iy)|^2 = 1 - y^6/72 + ... < 1: a loss"},
    {"implicit-loses-energy", "implicit-euler", "euler", "gains energy where backward Euler must lose it"},
    {"backwind-first-iteration", "backwind-euler", "rk4", "the same method for every k: no growth with k"},
    {"backwind-midpoint-order", "backwind-midpoint", "rk4", "order 4: higher than midpoint"},
    {"verlet-ghost-friction", "velocity-verlet", "implicit-euler", "backward Euler's loss is a steady drift"},
    {"verlet-symmetry-order", "velocity-verlet", "euler", "first order"},
    {"velocity-verlet-bounces", "velocity-verlet", "position-verlet", "ignores the reversed velocity"},
    {"position-verlet-bounces", "position-verlet", "velocity-verlet", "reads the reversed velocity"},
    {"verlet-start", "position-verlet", "velocity-verlet", "has no start option: both starts equal"},
    {"ab2-order", "ab2", "euler", "first order, not quadratic"},
    {"runge-kutta-orders", "rk4", "rk3", "third order where fourth is required"},
    {"euler-blows-up", "euler", "symplectic-euler", "bounded for omega h < 2: no blow-up"},
    {"velocity-sign-test", "velocity-verlet", "position-verlet", "a velocity-only repair cannot bounce it"},
    {"backwind-summary-sign", "backwind-euler", "midpoint", "both arms the same second-order method"},
    {"verlet-velocity-estimate", "position-verlet", "euler", "first-order positions: the correction is first order"},
    {"backwind-more-stable", "backwind-euler", "implicit-euler", "the converged method, A-stable: the k = 1 exception (midpoint's R(z)) disappears"},
    {"implicit-larger-steps", "implicit-euler", "euler", "the same method on both sides: no larger step anywhere"},
    {"smaller-steps-fix-blowups", "euler", "implicit-euler", "backward Euler divides E by 1 + (wh)^2: no gain at any dt"},
    {"velocity-scaling-fixes-blowups", "euler", "backwind-euler:correction=summary-slide",
     "R = 1 + z - z^2/2 moves x0 outward from rest: PE > E0, no scaling holds E"},
    {"euler-momentum", "velocity-verlet", "euler", "a control that drifts in L: the measurement decides nothing"},
    {"verlet-stiff-systems", "velocity-verlet", "implicit-euler", "A-stable: stable at 1/60 s on every chain"},
    {"energy-formulas", "rk4", "euler", "its own energy drifts (1 + (omega h)^2 per step): no formula can be judged"},
    {"verlet-game-winner", "rk4", "midpoint", "without RK-N among the rivals Verlet is much faster too: both halves hold"},
    // The notes' further sentences (experiments/claims/note_assertions.cpp).
    {"velocity-scaling-keeps-energy", "euler", "implicit-euler", "no blow-up to fix: every case outside the scope"},
    {"velocity-scaling-limits-growth", "euler", "implicit-euler", "no blow-up to fix: every case outside the scope"},
    {"velocity-damping-fixes-blowups", "euler", "implicit-euler", "no blow-up to fix: every case outside the scope"},
    {"explicit-local-errors", "midpoint", "euler", "one-step error h^2/2 s'': slope 2 where 3 is required"},
    {"runge-kutta-taylor-terms", "midpoint", "euler", "first order where RK-2's second is required"},
    {"backwind-odd-terms-cancel", "backwind-euler", "implicit-euler", "the converged method: 1/(1 - z) is off at z^2, order 1"},
    {"implicit-not-more-accurate", "implicit-euler", "implicit-midpoint", "second order: far more accurate than euler at every scene"},
    {"verlet-lossy-errors", "position-verlet", "implicit-euler", "backward Euler's loss is a steady drift: drag-like"},
    {"verlet-more-accurate", "velocity-verlet", "euler", "first order at the same work as every rival: less accurate everywhere"},
    {"runge-kutta-2-names", "backwind-euler", "midpoint", "both arms midpoint: the same method at every scene"},
    {"velocity-verlet-needs-no-start", "velocity-verlet", "position-verlet:start=motionless",
     "s0 = s1 errs by h v1: first order from the moving starts"},
};

TEST(ClaimCounterexample, EverySolverClaimHasOne) {
  for (const auto& c : claim_registry()) {
    if (c.solvers.empty()) continue;  // the timing claim: its counterexample is a benchmark file
    bool found = false;
    for (const auto& k : kCounterexamples) found = found || c.id == k.id;
    for (const char* id : testing::kOutOfScopeFlips) found = found || c.id == id;  // tests/claims_notes_test.cpp
    EXPECT_TRUE(found) << c.id;
  }
}

// What --substitute may replace is what the decision runs: every solver a decision asks
// for is listed in the claim's `solvers`, and every listed one is asked for.
TEST(ClaimCounterexample, SolverListsAreWhatTheDecisionsRun) {
  for (const auto& c : claim_registry()) {
    if (c.timing) continue;
    ClaimContext context;
    context.asked = std::make_shared<std::set<std::string>>();
    c.decide(context);
    EXPECT_EQ(*context.asked, std::set<std::string>(c.solvers.begin(), c.solvers.end())) << c.id;
  }
}

class ClaimCounterexampleRun : public ::testing::TestWithParam<Counterexample> {};

TEST_P(ClaimCounterexampleRun, FlipsTheVerdict) {
  const Counterexample& k = GetParam();
  const Claim& claim = find_claim(k.id);
  ClaimContext context;
  context.substitutions = parse_substitutions({std::string(k.from) + "=" + k.to}, {&claim});
  const auto results = run_claims({&claim}, context);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_NE(results[0].observed.verdict, claim.expected)
      << k.id << " with " << k.from << "=" << k.to << " (" << k.why << "): still "
      << verdict_name(results[0].observed.verdict) << "; " << results[0].observed.detail;
  EXPECT_EQ(claims_exit_code(results), 0);  // a counterexample run has no expectation to meet
}

INSTANTIATE_TEST_SUITE_P(Claim, ClaimCounterexampleRun, ::testing::ValuesIn(kCounterexamples),
                         [](const auto& info) {
                           std::string n = info.param.id;
                           for (char& ch : n) if (ch == '-') ch = '_';
                           return n;
                         });

// Bad --substitute input is exit 2 with one line naming what is valid, before any work.
TEST(ClaimCounterexample, BadSubstitutionsAreUsageErrors) {
  struct Bad { const char* args; const char* names; };
  for (const Bad& b : {Bad{"--only euler-adds-energy --substitute euler", "OLD=NEW"},
                       Bad{"--only euler-adds-energy --substitute euler=", "OLD=NEW"},
                       Bad{"--only euler-adds-energy --substitute euler=no-such-solver", "valid"},
                       Bad{"--only euler-adds-energy --substitute rk4=euler", "valid: euler"},
                       Bad{"--only no-such-claim --substitute euler=rk4", "valid"},
                       Bad{"--substitute euler=rk4", "--only"},
                       Bad{"--only inverse-mass-faster --substitute euler=rk4", "runs no solver"}}) {
    const auto r = testing::run_cli(std::string("claims ") + b.args);
    EXPECT_EQ(r.exit_code, 2) << b.args;
    EXPECT_TRUE(r.out.empty()) << b.args;  // no claim ran
    EXPECT_NE(r.err.find(b.names), std::string::npos) << b.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.args << ": " << r.err;
  }
}

TEST(ClaimCounterexample, CliRunsTheSubstitutedClaim) {
  const auto r = testing::run_cli("claims --only euler-adds-energy --substitute euler=implicit-euler --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"observed\":\"REFUTED\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"substituted\":true"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace solverlab
