// Whether a figure reads at a glance, checked on its description (no drawing needed): in
// each panel no two curves of different titles look the same (colour, marker where points
// are drawn, dash where a line is), at most 8 titled curves drawn as lines (marks alone and
// reference lines annotate them and are not counted) unless the panel says why
// (Panel::crowded_because), and no legend over the data (KeyPlace has no place inside the
// plot; the renderer puts every key outside, tests/figure_style_test.cpp checks the script).
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace solverlab {

// How many titled curves a panel may hold without a stated reason: about what a reader
// tells apart in one legend.
constexpr size_t most_curves_per_panel = 8;

// What a reader sees of a curve: its colour, its marker ("-" when no points are drawn) and
// its dash ("-" when no line is drawn).
std::string visible_look(Mark mark, const Look& look);

// What is wrong with the figure's style, one sentence each naming the figure and panel;
// empty when nothing is. A figure without a description (a transitional script) has none.
std::vector<std::string> style_problems(const Figure& figure);

}  // namespace solverlab
