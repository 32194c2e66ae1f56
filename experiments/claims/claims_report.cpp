#include "experiments/claims/claims_report.h"

#include <algorithm>
#include <sstream>

#include "solvers/registry.h"
#include "support/format.h"
#include "support/json.h"
#include "support/names.h"

namespace solverlab {

std::vector<ClaimResult> run_claims(const std::vector<const Claim*>& claims, const ClaimContext& context) {
  std::vector<ClaimResult> results;
  for (const Claim* c : claims)
    results.push_back({c, cached_observation(*c, context), !context.substitutions.empty()});
  return results;
}

std::vector<const Claim*> select_claims(const std::string& only) {
  std::vector<const Claim*> selected;
  if (only.empty()) {
    for (const auto& c : claim_registry()) selected.push_back(&c);
    return selected;
  }
  for (const auto& id : split_list(only)) selected.push_back(&find_claim(id));
  return selected;
}

std::map<std::string, std::string> parse_substitutions(const std::vector<std::string>& values,
                                                       const std::vector<const Claim*>& selected) {
  std::map<std::string, std::string> out;
  if (values.empty()) return out;
  if (selected.empty()) throw UsageError("claims: --substitute needs --only ID (the claim to run it on)");
  for (const auto& v : values) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == v.size() || out.count(v.substr(0, eq)))
      throw UsageError("claims: --substitute '" + v + "' is not OLD=NEW (once per OLD), e.g. "
                       "--substitute euler=implicit-euler");
    const std::string from = v.substr(0, eq), to = v.substr(eq + 1);
    for (const Claim* c : selected) {
      if (std::find(c->solvers.begin(), c->solvers.end(), from) != c->solvers.end()) continue;
      std::string valid;
      for (const auto& s : c->solvers) valid += (valid.empty() ? "" : ", ") + s;
      throw UsageError("claims: " + c->id + " runs no solver '" + from + "'; valid: " +
                       (valid.empty() ? "none (it runs no solver)" : valid));
    }
    try {
      make_solver(to);
    } catch (const UsageError& e) {
      throw UsageError(std::string("claims: --substitute ") + from + "=" + to + ": " + e.what());
    }
    out[from] = to;
  }
  return out;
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
    out << (r.substituted ? "subst " : r.passed() ? "ok    " : "FAIL  ") << c.id << "  expected "
        << verdict_name(c.expected) << (r.substituted ? " (unsubstituted)" : "") << ", observed "
        << verdict_name(r.observed.verdict) << "\n"
        << "      slide: " << c.slide << "\n      scope: " << c.scope << "\n      claim: " << c.statement << "\n";
    if (!c.condition.empty()) out << "      condition: " << c.condition << "\n";
    out << "      verdict on the slide: " << verdict_name(r.observed.verdict) << ": " << r.observed.detail << "\n";
    if (!r.observed.beyond.empty()) out << "      beyond the slide:\n";
    for (const auto& f : r.observed.beyond)
      out << "        " << verdict_name(f.verdict) << "  " << f.name << ": " << f.detail << "\n";
    out << "      a teacher can say: " << teacher_sentence(r) << "\n";
    for (const auto& e : r.observed.evidence) out << "        " << e.name << " = " << format_number(e.value) << "\n";
    if (!r.observed.cases.empty()) out << "      cases:\n";
    for (const auto& k : r.observed.cases)
      out << "        " << verdict_name(k.verdict) << "  " << k.settings << ": " << k.measure << " = "
          << format_number(k.value) << "\n";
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
    std::string cases = "[";
    for (const auto& k : r.observed.cases) {
      if (cases.size() > 1) cases += ",";
      JsonObject one;
      one.text("settings", k.settings).text("measure", k.measure).raw("value", json_number(k.value))
          .text("verdict", verdict_name(k.verdict));
      cases += one.str();
    }
    cases += "]";
    std::string beyond = "[";
    for (const auto& f : r.observed.beyond) {
      if (beyond.size() > 1) beyond += ",";
      JsonObject one;
      one.text("name", f.name).text("verdict", verdict_name(f.verdict)).text("detail", f.detail);
      beyond += one.str();
    }
    beyond += "]";
    std::string solvers = "[";  // the solvers the decision runs (the lab shows a solver's claims)
    for (const auto& name : c.solvers) solvers += (solvers.size() > 1 ? "," : "") + json_string(name);
    solvers += "]";
    JsonObject o;
    o.text("id", c.id).text("slide", c.slide).text("quote", c.quote).text("scope", c.scope)
        .text("statement", c.statement)
        .text("experiment", c.experiment).text("expected", verdict_name(c.expected))
        .text("condition", c.condition).text("reasoning", c.reasoning)
        .text("verdict", verdict_name(r.observed.verdict)).text("observed", verdict_name(r.observed.verdict))
        .text("detail", r.observed.detail).raw("beyond", beyond).text("teacher_sentence", teacher_sentence(r))
        .boolean("passed", r.passed()).boolean("substituted", r.substituted)
        .raw("evidence", evidence).raw("cases", cases).raw("solvers", solvers);
    if (s.size() > 1) s += ",\n ";
    s += o.str();
  }
  return s + "]";
}

static std::string cell(std::string s) {
  for (size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

std::string beyond_text(const std::vector<Finding>& beyond) {
  std::string s;
  for (const auto& f : beyond)
    s += (s.empty() ? "" : "; ") + f.name + ": " + verdict_name(f.verdict) + " (" + f.detail + ")";
  return s;
}

std::string claims_markdown(const std::vector<ClaimResult>& results) {
  std::string s = "| claim | slide | quote | scope | expected | verdict on the slide | beyond the slide | "
                  "a teacher can say | evidence |\n"
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& r : results) {
    const Claim& c = *r.claim;
    s += "| " + cell(c.id) + " | " + cell(c.slide) + " | " + cell(c.quote) + " | " + cell(c.scope) +
         " | " + cell(expected_text(c)) + " | " + (r.passed() ? "" : "**MISMATCH** ") +
         verdict_name(r.observed.verdict) + ": " + cell(r.observed.detail) + " | " +
         cell(beyond_text(r.observed.beyond)) + " | " + cell(teacher_sentence(r)) + " | " +
         cell(evidence_text(r.observed.evidence)) + " |\n";
  }
  return s;
}

int claims_exit_code(const std::vector<ClaimResult>& results) {
  for (const auto& r : results)
    if (!r.passed()) return 1;
  return 0;
}

}  // namespace solverlab
