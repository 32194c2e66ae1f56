// A claim of the course notes made a checked fact. Each claim is one file in
// experiments/claims/ defining `Claim my_claim();` and one line in claim_list.inc. It
// states where it comes from (slide title, exact quote), a testable statement with its
// thresholds, the project's expected verdict with the reasoning behind it, and a
// `decide` function that computes the evidence every time and returns the observed
// verdict. Nothing here states an observed number: verdicts come from computation.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

enum class Verdict { confirmed, refuted, depends, not_decided };
std::string verdict_name(Verdict v);  // "CONFIRMED", "REFUTED", "DEPENDS", "NOT DECIDED"

// One named figure that decided the claim, e.g. {"euler/harmonic energy factor", 1.0001}.
struct Evidence {
  std::string name;
  double value;
};

// Data for the claim's plot in the report: points of named series.
struct SeriesPoint {
  std::string series;
  double x, y;
};

// One case of a claim's sweep over its stated range: the settings it ran (e.g.
// "height=1 dt=0.01"), the one figure its verdict was read from, and that verdict.
struct ClaimCase {
  std::string settings;
  std::string measure;  // what `value` is, e.g. "bounces before sticking"
  double value;
  Verdict verdict;
};

// A finding beyond the slide: something the project checks that the slide's words do not
// say (another invariant, a stronger rival, a stricter reading, a case outside the slide's
// scope), with its own verdict, never folded into the verdict on the slide.
struct Finding {
  std::string name;  // what was checked, e.g. "angular momentum about the centre of mass"
  Verdict verdict = Verdict::not_decided;
  std::string detail;  // one generated sentence: what the figures showed
};

struct Observation {
  // The verdict on the slide's own assertion over the claim's `scope` only: CONFIRMED,
  // REFUTED (the claim's erratum then lists the correction), or DEPENDS when the
  // assertion holds on part of its scope (the detail says which part).
  Verdict verdict = Verdict::not_decided;
  std::string detail;  // one sentence: which side of the thresholds the figures fell
  std::vector<Finding> beyond;  // findings beyond the slide, each with its own verdict
  std::vector<Evidence> evidence;
  std::vector<SeriesPoint> points;
  std::vector<ClaimCase> cases;  // the sweep the verdict was combined from (the scope's cases)
};

// What a run of the claims may be given from outside.
struct ClaimContext {
  std::optional<std::string> bench_results;  // Google Benchmark JSON (inverse-mass-faster)
  // Counterexamples (--substitute OLD=NEW): every solver a decision runs is asked for
  // through solver(), so replacing one shows the decision can come out differently.
  std::map<std::string, std::string> substitutions;
  // `spec` itself, or its replacement when its full spec or its name (before ':') was
  // substituted.
  std::string solver(const std::string& spec) const;
  // When set, solver() records each name (before ':') it is asked for: a test checks that
  // a claim's `solvers` list is exactly what its decision runs.
  std::shared_ptr<std::set<std::string>> asked;
  std::string key() const;  // identifies the context for the observation cache
};

// The verdict of a sweep: the common verdict when every case agrees; NOT DECIDED when
// some case is; else DEPENDS. (REFUTED-where-it-should-hold is each claim's own rule.)
Verdict combine_cases(const std::vector<ClaimCase>& cases);
// For a claim that must hold everywhere in its range (an order, "works"): REFUTED when
// any case is, NOT DECIDED when any case is, else the common verdict.
Verdict everywhere(const std::vector<ClaimCase>& cases);
// "a, b and c" of the settings of the cases with verdict v.
std::string cases_with(const std::vector<ClaimCase>& cases, Verdict v);
// For a slide's modal words, read as words: "can"/"may" (somewhere) holds when at least
// one case holds, "often" (mostly) when more than half do; REFUTED otherwise, NOT DECIDED
// when an undecided case could change that.
Verdict somewhere(const std::vector<ClaimCase>& cases);
Verdict mostly(const std::vector<ClaimCase>& cases);
// The one generated sentence of a sweep's verdict: "in every case", or for DEPENDS
// "holds at A; does not at B", naming the cases.
std::string split_detail(const std::vector<ClaimCase>& cases, Verdict combined);

// How the report plots a claim's points (static: the suite draws figures from tables).
struct ClaimPlot {
  std::string xlabel, ylabel;
  bool logx = false, logy = false;
  std::string caption;  // what it shows and what to notice
};

struct Claim {
  std::string id;
  std::string slide;      // the slide's title in the notes
  std::string quote;      // exact words from the notes
  // The slide's assertion read in context (the neighbouring slides): which methods, step
  // sizes and scenes it speaks of. The verdict is decided over this scope only; whatever
  // the project adds goes into Observation::beyond.
  std::string scope;
  std::string statement;  // testable: problem, parameters, dt range, measure, thresholds
  std::string experiment; // what is run to decide it
  Verdict expected = Verdict::confirmed;
  std::string condition;  // for DEPENDS: the condition that splits it
  std::string reasoning;  // derivation or reference behind the expected verdict
  // For a slide the claim may find wrong: the correction. The report's errata list it
  // whenever the observed verdict is REFUTED (so the list follows the data).
  std::string erratum;
  ClaimPlot plot;         // empty xlabel: no figure
  bool timing = false;    // decided by benchmark results only: NOT DECIDED is no failure
  // The solvers (names, as in `solverlab list`) the decision runs: what --substitute may
  // replace. Each is asked for through ClaimContext::solver().
  std::vector<std::string> solvers;
  std::function<Observation(const ClaimContext&)> decide;
};

const std::vector<Claim>& claim_registry();
// Throws UsageError naming the valid ids.
const Claim& find_claim(const std::string& id);

// A claim's evaluation: the observation and whether it matched the expectation.
struct ClaimResult {
  const Claim* claim;
  Observation observed;
  // A timing claim left undecided (no benchmark file) is not a failure.
  bool substituted = false;  // a counterexample run: no expectation to meet
  bool passed() const {
    return substituted || observed.verdict == claim->expected ||
           (claim->timing && observed.verdict == Verdict::not_decided);
  }
};

ClaimResult evaluate(const Claim& claim, const ClaimContext& context);
// What a teacher can say: one sentence generated from the verdict on the slide, its
// detail, the erratum (when REFUTED) and the findings beyond the slide.
std::string teacher_sentence(const ClaimResult& r);
// The same evaluation, computed once per process and reused (claims command and suite).
const Observation& cached_observation(const Claim& claim, const ClaimContext& context);

// "a=1.5; b=2" for tables.
std::string evidence_text(const std::vector<Evidence>& evidence);

}  // namespace solverlab
