#include "support/parameters.h"

#include "support/format.h"
#include "support/names.h"
#include "support/errors.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace solverlab {

std::string Parameter::text() const {
  if (!choices.empty()) return choices[static_cast<size_t>(value)];
  return format_number(value);
}

std::string Parameter::range() const {
  if (!choices.empty()) {
    std::string r;
    for (const auto& c : choices) r += (r.empty() ? "" : "|") + c;
    return r;
  }
  if (integer) return "integer in [" + format_number(min) + ", " + format_number(max) + "]";
  return std::string(min_open ? "(" : "[") + format_number(min) + ", " + format_number(max) +
         (max_open ? ")" : "]");
}

Parameter& Parameters::real(std::string name, double value, double min, double max,
                            std::string unit, std::string help) {
  Parameter p;
  p.name = std::move(name);
  p.value = value;
  p.min = min;
  p.max = max;
  p.unit = std::move(unit);
  p.help = std::move(help);
  list_.push_back(std::move(p));
  return list_.back();
}

Parameter& Parameters::integer(std::string name, long value, long min, long max,
                               std::string help) {
  Parameter& p = real(std::move(name), double(value), double(min), double(max), "", std::move(help));
  p.integer = true;
  return p;
}

Parameter& Parameters::choice(std::string name, std::vector<std::string> choices,
                              std::string help) {
  Parameter& p = real(std::move(name), 0, 0, double(choices.size() - 1), "", std::move(help));
  p.choices = std::move(choices);
  return p;
}

Parameter& Parameters::flag(std::string name, bool value, std::string help) {
  Parameter& p = choice(std::move(name), {"false", "true"}, std::move(help));
  p.value = value ? 1 : 0;
  return p;
}

const Parameter& Parameters::find(const std::string& name) const {
  for (const auto& p : list_)
    if (p.name == name) return p;
  throw std::logic_error("no parameter named '" + name + "'");
}

double Parameters::get(const std::string& name) const { return find(name).value; }
long Parameters::get_integer(const std::string& name) const { return long(find(name).value); }
bool Parameters::get_flag(const std::string& name) const { return find(name).value != 0; }
std::string Parameters::get_choice(const std::string& name) const { return find(name).text(); }

std::string Parameters::names() const {
  std::string r;
  for (const auto& p : list_) r += (r.empty() ? "" : ", ") + p.name;
  return r.empty() ? "(none)" : r;
}

std::string Parameters::echo() const {
  std::string r;
  for (const auto& p : list_) r += (r.empty() ? "" : ";") + p.name + "=" + p.text();
  return r;
}

static bool parse_double(const std::string& text, double& out) {
  const auto x = parse_number(text);
  if (x) out = *x;
  return x.has_value();
}

void Parameters::set(const std::string& name, const std::string& text, const std::string& owner) {
  Parameter* p = nullptr;
  for (auto& q : list_)
    if (q.name == name) p = &q;
  if (!p) {
    std::vector<std::string> known;
    for (const auto& q : list_) known.push_back(q.name);
    throw UsageError("unknown parameter '" + name + "' for " + owner + ";" + did_you_mean(name, known) +
                     " valid: " + names());
  }
  const std::string what = owner + " " + name + "='" + text + "'";
  if (!p->choices.empty()) {
    for (size_t i = 0; i < p->choices.size(); ++i)
      if (p->choices[i] == text) {
        p->value = double(i);
        return;
      }
    throw UsageError(what + " is not valid; valid: " + p->range());
  }
  double x;
  if (!parse_double(text, x)) throw UsageError(what + " is not a number; valid: " + p->range());
  if (!std::isfinite(x)) throw UsageError(what + " is not finite; valid: " + p->range());
  if (p->integer && x != std::floor(x))
    throw UsageError(what + " is not an integer; valid: " + p->range());
  const bool below = p->min_open ? x <= p->min : x < p->min;
  const bool above = p->max_open ? x >= p->max : x > p->max;
  if (below || above) throw UsageError(what + " is out of range; valid: " + p->range());
  p->value = x;
}

void Parameters::set_all(const std::vector<std::string>& assignments, const std::string& owner) {
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("expected name=value for " + owner + ", got '" + a +
                       "'; valid names: " + names());
    set(a.substr(0, eq), a.substr(eq + 1), owner);
  }
}

}  // namespace solverlab
