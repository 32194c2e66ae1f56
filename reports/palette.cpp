#include "reports/palette.h"

#include <array>

#include "solvers/registry.h"

namespace solverlab {

// Okabe & Ito's colour-blind-safe set ("Color Universal Design", 2008) without its yellow
// (#F0E442, invisible on white) and black, then Paul Tol's "muted" scheme (SRON/EPS/TN/09-002,
// 2021) for the next six: thirteen colours, the first seven the most distinct.
const std::vector<std::string>& palette_colours() {
  static const std::vector<std::string> colours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                                   "#56B4E9", "#332288", "#882255", "#999933", "#117733",
                                                   "#CC6677", "#AA4499", "#8C510A"};
  return colours;
}

namespace {
// Point shapes as the second cue, filled and open in turn; not the cross (2), which marks a
// failed run (failure_point, experiments/figure.h).
const int kPoints[] = {7, 5, 9, 13, 11, 15, 6, 4, 8, 12, 10, 14, 1};
constexpr size_t kPointTypes = std::size(kPoints);
}  // namespace

Style palette_slot(size_t slot) {
  const size_t n = palette_colours().size(), round = slot / n;
  // Slots k and k + r*n share a colour; their point shapes differ by r (mod 13), so the
  // first n * 13 slots never share both.
  return {palette_colours()[slot % n], kPoints[(slot % n + round) % kPointTypes], 1 + int(round % 4)};
}

Style style_of(const Look& look) {
  Style s;
  switch (look.kind) {
    case LookKind::solver: {
      const std::string name = look.solver.substr(0, look.solver.find(':'));
      const auto& registry = solver_registry();
      size_t place = registry.size();
      for (size_t i = 0; i < registry.size(); ++i)
        if (registry[i].name == name) place = i;
      s = palette_slot(place);
      // The dash says the family: the library references dashed, the course's own solid; a
      // later round of the colours (a registry longer than the palette) dotted, dash-dotted or
      // dash-dot-dotted, so that a curve drawn without points still differs from the one whose colour
      // it repeats.
      const bool library = place < registry.size() && registry[place].family != "hand-written";
      const size_t round = (place / palette_colours().size()) % 3;
      s.dash = library ? std::array{2, 4, 5}[round] : std::array{1, 3, 5}[round];
      break;
    }
    case LookKind::slot: s = palette_slot(size_t(look.slot < 0 ? 0 : look.slot)); break;
    case LookKind::reference: s = {"#555555", 6, 2}; break;
    case LookKind::highlight: s = {"#000000", 6, 1}; break;
  }
  s.width = look.width;
  s.point_size = look.point_size;
  if (look.dash > 0) s.dash = look.dash;
  if (look.point > 0) s.point = look.point;
  return s;
}

Style style_of(const ReferenceLine& line) {
  Style s = style_of(line.look);
  s.dash = !line.dashed ? 1 : s.dash == 1 ? 2 : s.dash;
  return s;
}

}  // namespace solverlab
