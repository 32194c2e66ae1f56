// Command-line arguments of one subcommand: positionals, --name value / --name=value
// options, and repeatable ones (--set). Unknown options are a UsageError naming the
// valid ones, so a typo can never be silently ignored.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

class Arguments {
 public:
  // `valued`: options that take a value; `switches`: options that take none.
  Arguments(const std::vector<std::string>& args, const std::string& command,
            const std::vector<std::string>& valued, const std::vector<std::string>& switches);

  const std::vector<std::string>& positionals() const { return positionals_; }
  std::string positional(size_t index, const std::string& what) const;  // throws if missing
  void expect_positionals(size_t count) const;

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // The one value given; a UsageError when the option was given more than once.
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> all(const std::string& name) const;     // every one, in order
  std::string required(const std::string& name) const;

  double number(const std::string& name) const;  // throws UsageError if not a number
  std::optional<double> optional_number(const std::string& name) const;
  long integer(const std::string& name, long fallback, long min) const;
  // The value of --name, one of `valid` (the first is the default).
  std::string choice(const std::string& name, const std::vector<std::string>& valid) const;

 private:
  std::string command_;
  std::vector<std::string> positionals_;
  std::map<std::string, std::vector<std::string>> values_;
};

}  // namespace solverlab
