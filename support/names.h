// Names a user types: looking one up in a registry (with a "did you mean" for a typo) and
// splitting a comma-separated list of them.
#pragma once

#include <string>
#include <vector>

#include "support/errors.h"

namespace solverlab {

// "a,b,c" -> {"a", "b", "c"}; "" -> {""} (the caller decides whether empty names are valid).
std::vector<std::string> split_list(const std::string& text, char separator = ',');

// "a", "a and b", "a, b and c": names listed in a sentence.
std::string join_words(const std::vector<std::string>& names);

// A word of a shell command line that a user can paste: as it is when it holds only safe
// characters, else in single quotes ("out dir" -> "'out dir'").
std::string shell_word(const std::string& word);

// The names among `candidates` closest to `name` by edit distance (insertions, deletions,
// substitutions and swaps of neighbours), when close enough to be a typo: at most a third
// of the name's length, and at least 1. Also a name that starts with `name`.
std::vector<std::string> close_names(const std::string& name, const std::vector<std::string>& candidates);
// " did you mean 'kepler'?" (or "'a' or 'b'"), or "" when nothing is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

// The entry whose `key` member is `name` in a registry (claims: &Claim::id); throws
// UsageError "unknown <what> 'name'; did you mean 'x'? valid: a, b, c".
template <class Entries, class Key>
const typename Entries::value_type& find_by_key(const Entries& entries, Key key, const std::string& name,
                                                const std::string& what) {
  std::vector<std::string> names;
  for (const auto& e : entries) {
    if (e.*key == name) return e;
    names.push_back(e.*key);
  }
  std::string valid;
  for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
  throw UsageError("unknown " + what + " '" + name + "';" + did_you_mean(name, names) + " valid: " + valid);
}

// The entry named `name` in a registry (problems, solvers, experiments: anything with a
// `name`), as find_by_key.
template <class Entries>
const typename Entries::value_type& find_by_name(const Entries& entries, const std::string& name,
                                                 const std::string& what) {
  return find_by_key(entries, &Entries::value_type::name, name, what);
}

}  // namespace solverlab
