#include "reports/figure_style.h"

#include <map>

#include "reports/palette.h"

namespace solverlab {

std::string visible_look(Mark mark, const Look& look) {
  const Style s = style_of(look);
  const bool points = mark == Mark::points || mark == Mark::line_and_points;
  const bool line = mark == Mark::line || mark == Mark::line_and_points;
  return s.colour + " marker " + (points ? std::to_string(s.point) : "-") + " dash " +
         (line ? std::to_string(s.dash) : "-") + (mark == Mark::boxes ? " boxes" : "");
}

namespace {

void check_panel(const Figure& f, const Panel& p, const std::string& where, std::vector<std::string>& problems) {
  std::map<std::string, std::string> title_of_look;  // visible look -> the first title drawn with it
  std::map<std::string, bool> titles;  // the curves: titled series drawn as lines
  auto see = [&](const std::string& title, const std::string& look) {
    if (title.empty()) return;  // a curve out of the legend (a run's end marker, a piece of a titled curve)
    const auto [it, fresh] = title_of_look.emplace(look, title);
    if (!fresh && it->second != title)
      problems.push_back(f.name + where + ": '" + it->second + "' and '" + title + "' look the same (" + look + ")");
  };
  for (const auto& s : p.series) {
    see(s.title, visible_look(s.mark, s.look));
    // Marks alone (rings, a run's end) and reference lines annotate the curves: not counted.
    if (!s.title.empty() && (s.mark == Mark::line || s.mark == Mark::line_and_points)) titles[s.title] = true;
  }
  for (const auto& l : p.lines) {
    const Style st = style_of(l);
    see(l.title, st.colour + " marker - dash " + std::to_string(st.dash));
  }
  if (titles.size() > most_curves_per_panel && p.crowded_because.empty())
    problems.push_back(f.name + where + ": " + std::to_string(titles.size()) + " curves (more than " +
                       std::to_string(most_curves_per_panel) + ") and no reason given (Panel::crowded_because)");
}

}  // namespace

std::vector<std::string> style_problems(const Figure& f) {
  std::vector<std::string> problems;
  for (size_t i = 0; i < f.panels.size(); ++i)
    check_panel(f, f.panels[i], ", panel " + std::to_string(i + 1) + " '" + f.panels[i].title + "'", problems);
  for (size_t k = 0; k < f.frames.size(); ++k)
    for (size_t i = 0; i < f.frames[k].size(); ++i)
      check_panel(f, f.frames[k][i], ", frame " + std::to_string(k + 1) + " panel " + std::to_string(i + 1), problems);
  return problems;
}

}  // namespace solverlab
