#include <map>
#include <memory>
#include <mutex>

#include "experiments/claims/claim.h"
#include "support/csv.h"

namespace solverlab {

#define SOLVERLAB_CLAIM(function) Claim function();
#include "experiments/claims/claim_list.inc"
#undef SOLVERLAB_CLAIM

const std::vector<Claim>& claim_registry() {
  static const std::vector<Claim> entries = {
#define SOLVERLAB_CLAIM(function) function(),
#include "experiments/claims/claim_list.inc"
#include "support/errors.h"
#undef SOLVERLAB_CLAIM
  };
  return entries;
}

const Claim& find_claim(const std::string& id) {
  std::string valid;
  for (const auto& c : claim_registry()) {
    if (c.id == id) return c;
    valid += (valid.empty() ? "" : ", ") + c.id;
  }
  throw UsageError("unknown claim '" + id + "'; valid: " + valid);
}

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::confirmed: return "CONFIRMED";
    case Verdict::refuted: return "REFUTED";
    case Verdict::depends: return "DEPENDS";
    case Verdict::not_decided: return "NOT DECIDED";
  }
  return "?";
}

ClaimResult evaluate(const Claim& claim, const ClaimContext& context) {
  return {&claim, claim.decide(context)};
}

const Observation& cached_observation(const Claim& claim, const ClaimContext& context) {
  // The suite's cases may run on several threads; each claim is computed once per
  // (claim, benchmark file), and a computed observation never changes.
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Observation>> cache;
  static std::map<std::string, std::unique_ptr<std::once_flag>> flags;
  const std::string key = claim.id + "\n" + context.bench_results.value_or("");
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
