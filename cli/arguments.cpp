#include "cli/arguments.h"
#include "support/errors.h"
#include "support/format.h"

#include <algorithm>
#include <charconv>
#include <cmath>


namespace solverlab {

static std::string join_options(const std::vector<std::string>& a,
                                const std::vector<std::string>& b) {
  std::string r;
  for (const auto* list : {&a, &b})
    for (const auto& s : *list) r += (r.empty() ? "--" : ", --") + s;
  return r.empty() ? "(none)" : r;
}

Arguments::Arguments(const std::vector<std::string>& args, const std::string& command,
                     const std::vector<std::string>& valued,
                     const std::vector<std::string>& switches)
    : command_(command) {
  auto contains = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), text;
    const auto eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      text = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (contains(switches, name) && !inline_value) {
      values_[name].push_back("");
    } else if (contains(valued, name)) {
      if (!inline_value) {
        if (i + 1 >= args.size())
          throw UsageError(command_ + ": option --" + name + " needs a value");
        text = args[++i];
      }
      values_[name].push_back(text);
    } else {
      throw UsageError(command_ + ": unknown option --" + name +
                       "; valid: " + join_options(valued, switches));
    }
  }
}

std::string Arguments::positional(size_t index, const std::string& what) const {
  if (index >= positionals_.size()) throw UsageError(command_ + ": missing " + what);
  return positionals_[index];
}

void Arguments::expect_positionals(size_t count) const {
  if (positionals_.size() > count)
    throw UsageError(command_ + ": unexpected argument '" + positionals_[count] + "'");
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  // A single-valued option given twice is a mistake to report, not "the last one wins".
  if (it->second.size() > 1)
    throw UsageError(command_ + ": --" + name + " given " + std::to_string(it->second.size()) +
                     " times ('" + it->second[0] + "', '" + it->second[1] + "'); it takes one value");
  return it->second.back();
}

std::vector<std::string> Arguments::all(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::string Arguments::required(const std::string& name) const {
  auto v = value(name);
  if (!v) throw UsageError(command_ + ": --" + name + " is required");
  return *v;
}

double Arguments::number(const std::string& name) const {
  const std::string text = required(name);
  auto x = parse_number(text);
  if (!x) throw UsageError(command_ + ": --" + name + "='" + text + "' is not a number");
  return *x;
}

std::optional<double> Arguments::optional_number(const std::string& name) const {
  if (!has(name)) return std::nullopt;
  return number(name);
}

long Arguments::integer(const std::string& name, long fallback, long min) const {
  if (!has(name)) return fallback;
  const double x = number(name);
  if (x != std::floor(x) || x < double(min) || x > 9e18)
    throw UsageError(command_ + ": --" + name + "='" + *value(name) +
                     "' must be an integer >= " + std::to_string(min));
  return long(x);
}

}  // namespace solverlab

namespace solverlab {

std::string Arguments::choice(const std::string& name, const std::vector<std::string>& valid) const {
  const std::string v = value(name).value_or(valid.front());
  if (std::find(valid.begin(), valid.end(), v) != valid.end()) return v;
  std::string list;
  for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
  throw UsageError(command_ + ": --" + name + "='" + v + "' is not valid; valid: " + list);
}

}  // namespace solverlab
