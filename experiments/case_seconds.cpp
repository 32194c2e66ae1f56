#include "experiments/case_seconds.h"

#include <string_view>
#include <unordered_map>

namespace solverlab {

namespace {

struct Recorded {
  std::string_view id;
  double full, quick;  // seconds; -1: not recorded
};

// {"case id", CPU seconds in the full run, in the quick run}, one line per case, generated;
// see its first lines.
constexpr Recorded recorded[] = {
#include "experiments/case_seconds.inc"
};

}  // namespace

std::optional<double> recorded_case_seconds(const std::string& case_id, bool quick) {
  static const auto by_id = [] {
    std::unordered_map<std::string_view, const Recorded*> m;
    for (const auto& r : recorded) m.emplace(r.id, &r);
    return m;
  }();
  const auto it = by_id.find(case_id);
  if (it == by_id.end()) return std::nullopt;
  const double seconds = quick ? it->second->quick : it->second->full;
  if (seconds < 0) return std::nullopt;
  return seconds;
}

}  // namespace solverlab
