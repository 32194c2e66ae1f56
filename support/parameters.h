// Named, ranged, documented settings: a problem's parameters and a solver's options.
// Every setting has a name, a unit, a default and a valid range, and is echoed into
// every result row so that no setting can be silently ignored (docs/architecture.md).
#pragma once

#include <string>
#include <vector>

#include "support/errors.h"  // set() throws UsageError

namespace solverlab {

struct Parameter {
  std::string name;
  double value = 0;  // for a choice: the index into `choices`
  double min = 0, max = 0;
  bool min_open = false, max_open = false;  // open ends exclude the bound itself
  bool integer = false;
  std::vector<std::string> choices;  // non-empty: a named choice (a bool is {false, true})
  std::string unit;                  // empty: dimensionless
  std::string help;

  std::string text() const;   // the value as the user would type it
  std::string range() const;  // the valid range as text, e.g. "[0, 1)" or "course|event"
};

class Parameters {
 public:
  Parameter& real(std::string name, double value, double min, double max, std::string unit,
                  std::string help);
  Parameter& integer(std::string name, long value, long min, long max, std::string help);
  Parameter& choice(std::string name, std::vector<std::string> choices, std::string help);
  Parameter& flag(std::string name, bool value, std::string help);

  double get(const std::string& name) const;
  long get_integer(const std::string& name) const;
  bool get_flag(const std::string& name) const;
  std::string get_choice(const std::string& name) const;

  // Parses and range-checks `text`; throws UsageError naming what is valid.
  // `owner` names the problem or solver in the message.
  void set(const std::string& name, const std::string& text, const std::string& owner);
  // Applies "k=v" assignments in order.
  void set_all(const std::vector<std::string>& assignments, const std::string& owner);

  const std::vector<Parameter>& all() const { return list_; }
  bool empty() const { return list_.empty(); }
  std::string names() const;  // "a, b, c"
  std::string echo() const;   // "a=1;b=2", for result rows

 private:
  const Parameter& find(const std::string& name) const;
  std::vector<Parameter> list_;
};

}  // namespace solverlab
