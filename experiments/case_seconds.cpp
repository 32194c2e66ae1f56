#include "experiments/case_seconds.h"

#include <string_view>
#include <unordered_map>

namespace solverlab {

namespace {

struct Recorded {
  std::string_view id;
  double seconds;
};

// {"case id", CPU seconds}, one line per case, generated; see its first lines.
constexpr Recorded recorded[] = {
#include "experiments/case_seconds.inc"
};

}  // namespace

std::optional<double> recorded_case_seconds(const std::string& case_id) {
  static const auto by_id = [] {
    std::unordered_map<std::string_view, double> m;
    for (const auto& r : recorded) m.emplace(r.id, r.seconds);
    return m;
  }();
  const auto it = by_id.find(case_id);
  if (it == by_id.end()) return std::nullopt;
  return it->second;
}

}  // namespace solverlab
