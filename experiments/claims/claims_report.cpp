#include "experiments/claims/claims_report.h"

#include <sstream>

#include "support/json.h"
#include "support/format.h"

namespace solverlab {

std::vector<ClaimResult> run_claims(const std::vector<const Claim*>& claims, const ClaimContext& context) {
  std::vector<ClaimResult> results;
  for (const Claim* c : claims) results.push_back({c, cached_observation(*c, context)});
  return results;
}

std::vector<const Claim*> select_claims(const std::string& only) {
  std::vector<const Claim*> selected;
  if (only.empty()) {
    for (const auto& c : claim_registry()) selected.push_back(&c);
    return selected;
  }
  size_t start = 0;
  while (start <= only.size()) {
    const auto comma = only.find(',', start);
    selected.push_back(&find_claim(only.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return selected;
}

static std::string expected_text(const Claim& c) {
  std::string s = verdict_name(c.expected);
  if (!c.condition.empty()) s.append(" (").append(c.condition).append(")");
  return s;
}

std::string claims_text(const std::vector<ClaimResult>& results) {
  std::ostringstream out;
  int failed = 0;
  for (const auto& r : results) {
    const Claim& c = *r.claim;
    failed += !r.passed();
    out << (r.passed() ? "ok    " : "FAIL  ") << c.id << "  expected " << verdict_name(c.expected)
        << ", observed " << verdict_name(r.observed.verdict) << "\n"
        << "      slide: " << c.slide << "\n      claim: " << c.statement << "\n";
    if (!c.condition.empty()) out << "      condition: " << c.condition << "\n";
    out << "      " << r.observed.detail << "\n";
    for (const auto& e : r.observed.evidence) out << "        " << e.name << " = " << format_number(e.value) << "\n";
  }
  out << results.size() - failed << " of " << results.size() << " claims as expected\n";
  return out.str();
}

std::string claims_json(const std::vector<ClaimResult>& results) {
  std::string s = "[";
  for (const auto& r : results) {
    const Claim& c = *r.claim;
    std::string evidence = "{";
    for (const auto& e : r.observed.evidence) {
      if (evidence.size() > 1) evidence += ",";
      evidence.append(json_string(e.name)).append(":").append(json_number(e.value));
    }
    evidence += "}";
    JsonObject o;
    o.text("id", c.id).text("slide", c.slide).text("quote", c.quote).text("statement", c.statement)
        .text("experiment", c.experiment).text("expected", verdict_name(c.expected))
        .text("condition", c.condition).text("reasoning", c.reasoning)
        .text("observed", verdict_name(r.observed.verdict)).text("detail", r.observed.detail)
        .boolean("passed", r.passed()).raw("evidence", evidence);
    if (s.size() > 1) s += ",\n ";
    s += o.str();
  }
  return s + "]";
}

static std::string cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

std::string claims_markdown(const std::vector<ClaimResult>& results) {
  std::string s = "| claim | slide | quote | statement | expected | observed | evidence |\n"
                  "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& r : results) {
    const Claim& c = *r.claim;
    s += "| " + cell(c.id) + " | " + cell(c.slide) + " | " + cell(c.quote) + " | " + cell(c.statement) +
         " | " + cell(expected_text(c)) + " | " + (r.passed() ? "" : "**MISMATCH** ") +
         verdict_name(r.observed.verdict) + " | " + cell(evidence_text(r.observed.evidence)) + " |\n";
  }
  return s;
}

int claims_exit_code(const std::vector<ClaimResult>& results) {
  for (const auto& r : results)
    if (!r.passed()) return 1;
  return 0;
}

}  // namespace solverlab
