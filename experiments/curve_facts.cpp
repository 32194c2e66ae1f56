#include "experiments/curve_facts.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "experiments/experiment.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

std::vector<Curve> curves_of(const CsvTable& table, const std::string& series, const std::string& x,
                             const std::string& y) {
  std::vector<Curve> curves;
  for (const auto& name : distinct(table, series)) {
    Curve c{name, {}};
    for (const auto& r : table.records()) {
      if (r.text(series) != name) continue;
      const auto px = parse_number(r.text(x)), py = parse_number(r.text(y));  // NA: a failed run
      if (px && py && std::isfinite(*px) && std::isfinite(*py)) c.points.emplace_back(*px, *py);
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

bool curves_coincide(const Curve& a, const Curve& b, double relative) {
  if (a.points.size() != b.points.size() || a.points.size() < 2) return false;
  for (size_t i = 0; i < a.points.size(); ++i) {
    const auto [xa, ya] = a.points[i];
    const auto [xb, yb] = b.points[i];
    if (std::abs(xa - xb) > 1e-12 * std::max(std::abs(xa), std::abs(xb))) return false;
    if (std::abs(ya - yb) > relative * std::max(std::abs(ya), std::abs(yb))) return false;
  }
  return true;
}

std::vector<std::vector<std::string>> coinciding_groups(const std::vector<Curve>& curves, double relative) {
  // Union-find over the pairs that coincide; groups listed by their first curve.
  std::vector<size_t> root(curves.size());
  std::iota(root.begin(), root.end(), size_t(0));
  const auto find = [&](size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (size_t i = 0; i < curves.size(); ++i)
    for (size_t j = i + 1; j < curves.size(); ++j)
      if (curves_coincide(curves[i], curves[j], relative)) root[find(j)] = find(i);
  std::vector<std::vector<std::string>> groups;
  std::vector<size_t> group_root;
  for (size_t i = 0; i < curves.size(); ++i) {
    const size_t r = find(i);
    const auto at = std::find(group_root.begin(), group_root.end(), r);
    if (at == group_root.end()) {
      group_root.push_back(r);
      groups.push_back({curves[i].name});
    } else {
      groups[size_t(at - group_root.begin())].push_back(curves[i].name);
    }
  }
  std::erase_if(groups, [](const auto& g) { return g.size() < 2; });
  return groups;
}

std::string coincidence_sentence(const std::vector<Curve>& curves, double relative) {
  const auto groups = coinciding_groups(curves, relative);
  if (groups.empty()) return "";
  std::string text;
  for (const auto& g : groups) text += (text.empty() ? "" : "; ") + join_words(g);
  return " Drawn on top of each other (within " + format_significant(100 * relative, 2) +
         " % at every point): " + text + ".";
}

std::string range_sentence(const std::vector<Curve>& curves, bool logy) {
  std::string text;
  bool hidden = false;
  for (const auto& c : curves) {
    if (c.points.empty()) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : c.points) lo = std::min(lo, p.second), hi = std::max(hi, p.second);
    hidden = hidden || (logy && lo <= 0);
    text += (text.empty() ? "" : "; ") + c.name + " " + format_significant(lo, 2) + " to " +
            format_significant(hi, 2);
  }
  if (text.empty()) return "";
  return " Per curve, the smallest and largest value: " + text + "." +
         (hidden ? " Values at or below 0 are not on the log axis." : "");
}

}  // namespace solverlab
