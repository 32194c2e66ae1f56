#include <map>
#include <memory>
#include <mutex>

#include "experiments/claims/claim.h"
#include "support/csv.h"
#include "support/errors.h"
#include "support/names.h"

namespace solverlab {

#define SOLVERLAB_CLAIM(function) Claim function();
#include "experiments/claims/claim_list.inc"
#undef SOLVERLAB_CLAIM

const std::vector<Claim>& claim_registry() {
  static const std::vector<Claim> entries = {
#define SOLVERLAB_CLAIM(function) function(),
#include "experiments/claims/claim_list.inc"
#undef SOLVERLAB_CLAIM
  };
  return entries;
}

const Claim& find_claim(const std::string& id) { return find_by_key(claim_registry(), &Claim::id, id, "claim"); }

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::confirmed: return "CONFIRMED";
    case Verdict::refuted: return "REFUTED";
    case Verdict::depends: return "DEPENDS";
    case Verdict::not_decided: return "NOT DECIDED";
  }
  return "?";
}

std::string ClaimContext::solver(const std::string& spec) const {
  if (asked) asked->insert(spec.substr(0, spec.find(':')));
  if (auto it = substitutions.find(spec); it != substitutions.end()) return it->second;
  if (auto it = substitutions.find(spec.substr(0, spec.find(':'))); it != substitutions.end())
    return it->second;
  return spec;
}

std::string ClaimContext::key() const {
  std::string k = bench_results.value_or("");
  for (const auto& [from, to] : substitutions) k += "\n" + from + "=" + to;
  return k;
}

Verdict combine_cases(const std::vector<ClaimCase>& cases) {
  if (cases.empty()) return Verdict::not_decided;
  for (const auto& c : cases)
    if (c.verdict == Verdict::not_decided) return Verdict::not_decided;
  for (const auto& c : cases)
    if (c.verdict != cases.front().verdict) return Verdict::depends;
  return cases.front().verdict;
}

Verdict everywhere(const std::vector<ClaimCase>& cases) {
  for (const auto& c : cases)
    if (c.verdict == Verdict::refuted) return Verdict::refuted;
  return combine_cases(cases);
}

std::string cases_with(const std::vector<ClaimCase>& cases, Verdict v) {
  std::vector<std::string> names;
  for (const auto& c : cases)
    if (c.verdict == v) names.push_back(c.settings);
  return names.empty() ? "none" : join_words(names);
}

Verdict somewhere(const std::vector<ClaimCase>& cases) {
  if (cases.empty()) return Verdict::not_decided;
  bool undecided = false;
  for (const auto& c : cases) {
    if (c.verdict == Verdict::confirmed) return Verdict::confirmed;
    undecided = undecided || c.verdict == Verdict::not_decided;
  }
  return undecided ? Verdict::not_decided : Verdict::refuted;
}

Verdict mostly(const std::vector<ClaimCase>& cases) {
  size_t holds = 0, undecided = 0;
  for (const auto& c : cases) holds += c.verdict == Verdict::confirmed, undecided += c.verdict == Verdict::not_decided;
  if (cases.empty()) return Verdict::not_decided;
  if (2 * holds > cases.size()) return Verdict::confirmed;
  return 2 * (holds + undecided) > cases.size() ? Verdict::not_decided : Verdict::refuted;
}

std::string split_detail(const std::vector<ClaimCase>& cases, Verdict combined) {
  switch (combined) {
    case Verdict::confirmed: return "holds in every case (" + std::to_string(cases.size()) + ")";
    case Verdict::refuted: return "fails in every case (" + std::to_string(cases.size()) + ")";
    case Verdict::depends:
      return "holds at " + cases_with(cases, Verdict::confirmed) + "; does not at " + cases_with(cases, Verdict::refuted);
    case Verdict::not_decided: return "not decided at " + cases_with(cases, Verdict::not_decided);
  }
  return "";
}

std::string teacher_sentence(const ClaimResult& r) {
  const Claim& c = *r.claim;
  const Observation& o = r.observed;
  std::string s;
  switch (o.verdict) {
    case Verdict::confirmed: s = "Cite the slide as written: " + o.detail; break;
    case Verdict::refuted:
      s = "Cite the slide with its correction, " + (c.erratum.empty() ? std::string("none written yet") : c.erratum) +
          " (measured: " + o.detail + ")";
      break;
    case Verdict::depends: s = "Cite the slide for part of its scope only: " + o.detail; break;
    case Verdict::not_decided: s = "Do not cite the slide from this run: " + o.detail; break;
  }
  if (!o.beyond.empty()) {
    s += "; beyond the slide, ";
    for (size_t i = 0; i < o.beyond.size(); ++i)
      s += (i ? ", " : "") + o.beyond[i].name + ": " + verdict_name(o.beyond[i].verdict);
  }
  return s + ".";
}

ClaimResult evaluate(const Claim& claim, const ClaimContext& context) {
  return {&claim, claim.decide(context), !context.substitutions.empty()};
}

const Observation& cached_observation(const Claim& claim, const ClaimContext& context) {
  // The suite's cases may run on several threads; each claim is computed once per
  // (claim, benchmark file), and a computed observation never changes.
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Observation>> cache;
  static std::map<std::string, std::unique_ptr<std::once_flag>> flags;
  const std::string key = claim.id + "\n" + context.key();
  std::once_flag* flag;
  {
    std::lock_guard lock(mutex);
    auto& f = flags[key];
    if (!f) f = std::make_unique<std::once_flag>();
    flag = f.get();
  }
  std::call_once(*flag, [&] {
    auto o = std::make_unique<Observation>(claim.decide(context));
    std::lock_guard lock(mutex);
    cache[key] = std::move(o);
  });
  std::lock_guard lock(mutex);
  return *cache.at(key);
}

std::string evidence_text(const std::vector<Evidence>& evidence) {
  std::string s;
  for (const auto& e : evidence) s += (s.empty() ? "" : "; ") + e.name + "=" + csv_number(e.value);
  return s;
}

}  // namespace solverlab
