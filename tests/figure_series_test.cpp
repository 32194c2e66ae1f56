// Every series a figure's data holds is drawn, in every figure of the
// quick suite. What a figure draws is asked of gnuplot itself: its own script re-run with
// `set table` lists every curve with its title and the type of each point (i: in range),
// independently of the C++ that wrote the filters. A curve whose title names a value of its
// CSV (a solver, a claim's series; also "rk4 4.01", "rk4: GAIN") is a series of the data,
// and when the CSV holds a row of that value that is not a failed run, the curve must have a
// point in range; every curve's title must be legend text of the drawn SVG. The claim figure
// of the backwind summary sign failed both ways round before the fix: its series
// "summary slide, literal (-sErr/2)" was listed in the legend but had no point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "experiments/experiment.h"
#include "tests/suite_helpers.h"

namespace solverlab {
namespace {

namespace fs = std::filesystem;

struct Curve {
  std::string title;
  int in_range = 0;
  std::vector<std::pair<double, double>> points = {};  // the points in range, as gnuplot read them
  int joined = 0;  // in-range points right after another one: a line is drawn between them
};

// gnuplot's table of what `name`.gp in `folder` plots (the format's output goes nowhere).
// The script runs from a copy without its `set format` lines, which would also format the
// table's numbers ("10^{-2}").
std::vector<Curve> plotted_curves(const std::string& folder, const std::string& name) {
  const std::string table = testing::work_dir() + "/" + name + ".table";
  const std::string copy = fs::absolute(testing::work_dir() + "/" + name + ".gp").string();
  {
    std::istringstream in(testing::read_file(folder + "/" + name + ".gp"));
    std::ofstream out(copy);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("set format", 0) != 0) out << line << "\n";
  }
  const std::string command = "cd '" + folder + "' && gnuplot -e \"fmt='svg'; out='/dev/null'; set table '" +
                              fs::absolute(table).string() + "'\" '" + copy + "' >/dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<Curve> curves;
  std::istringstream in(testing::read_file(table));
  bool previous_in_range = false;
  for (std::string line; std::getline(in, line);) {
    const bool in_range = line.size() > 2 && line[0] != '#' && line.substr(line.size() - 2) == " i";
    if (!curves.empty() && in_range && previous_in_range) ++curves.back().joined;
    previous_in_range = in_range;
    const std::string key = "# Curve title: \"";
    if (line.rfind(key, 0) == 0) curves.push_back({line.substr(key.size(), line.size() - key.size() - 1)});
    else if (!curves.empty() && line.size() > 2 && line[0] != '#' && line.substr(line.size() - 2) == " i") {
      ++curves.back().in_range;
      double x = 0, y = 0;
      if (std::sscanf(line.c_str(), " %lf %lf", &x, &y) == 2) curves.back().points.emplace_back(x, y);
    }
  }
  return curves;
}

// The text of every <text> element of an SVG, its <tspan>s joined, entities decoded.
std::vector<std::string> svg_texts(const std::string& svg) {
  std::vector<std::string> texts;
  for (size_t at = svg.find("<text"); at != std::string::npos; at = svg.find("<text", at + 1)) {
    const size_t end = svg.find("</text>", at);
    std::string text;
    bool tag = false;
    for (size_t i = at; i < end; ++i) {
      if (svg[i] == '<' || svg[i] == '>') tag = svg[i] == '<';
      else if (!tag) text += svg[i];
    }
    for (auto [entity, c] : {std::pair{"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}})
      for (size_t p = text.find(entity); p != std::string::npos; p = text.find(entity, p))
        text.replace(p, std::string(entity).size(), c);
    texts.push_back(text);
  }
  return texts;
}

// The rows of `table` whose field in some column is the series a curve title names (the
// title itself, or the title up to " " or ":"), and which do not record a failed run.
int drawable_rows_named_by(const CsvTable& table, const std::string& title) {
  const int failure = table.column("failure");
  int rows = 0;
  for (const auto& row : table.rows) {
    if (failure >= 0 && !row[size_t(failure)].empty()) continue;
    for (const auto& field : row)
      if (!field.empty() && title.rfind(field, 0) == 0 &&
          (title.size() == field.size() || title[field.size()] == ' ' || title[field.size()] == ':')) {
        ++rows;
        break;
      }
  }
  return rows;
}

// gnuplot's enhanced text draws "E_0" as "E" and a subscript "0": compare without markup.
std::string without_markup(std::string s) {
  std::erase_if(s, [](char c) { return c == '{' || c == '}' || c == '^' || c == '_'; });
  return s;
}

TEST(SuiteFigures, EverySeriesOfTheDataIsDrawnAndInTheLegend) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  int figures = 0, checked = 0;
  for (const auto& e : experiment_registry()) {
    const std::string folder = s.dir + "/" + e.name;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".gp") continue;
      ++figures;
      const std::string name = entry.path().stem().string();
      const std::string script = testing::read_file(entry.path().string());
      if (script.find("\nset terminal gif animate") != std::string::npos) continue;  // a GIF: animations_test.cpp
      const auto data = script.find("data = '");
      ASSERT_NE(data, std::string::npos) << name;
      const std::string csv = script.substr(data + 8, script.find('\'', data + 8) - data - 8);
      const CsvTable table = read_csv(folder + "/" + csv);
      std::vector<std::string> legend;
      for (const auto& t : svg_texts(testing::read_file(folder + "/" + name + ".svg"))) legend.push_back(without_markup(t));
      // A title may stand for several curves: a series drawn in pieces (one per panel), or
      // listed again by a grid's shared key (a curve with no point): their points count together.
      std::map<std::string, int> in_range;
      const auto curves = plotted_curves(folder, name);
      for (const auto& curve : curves) in_range[curve.title] += curve.in_range;
      for (const auto& curve : curves) {
        EXPECT_NE(std::find(legend.begin(), legend.end(), without_markup(curve.title)), legend.end())
            << name << ": curve '" << curve.title << "' is not legend text of its SVG";
        if (drawable_rows_named_by(table, curve.title) == 0) continue;
        ++checked;
        EXPECT_GT(in_range[curve.title], 0) << name << ": the data holds series '" << curve.title
                                            << "' but its curve has no point (a filter that never matches?)";
      }
    }
  }
  EXPECT_GT(figures, 50);
  EXPECT_GT(checked, 200);
}

// Every figure's title is drawn as written: it is plain text, not gnuplot's enhanced
// markup, where '&' swallowed text ("Better-&-Better" drew "Better- Better") and '_' makes
// a subscript ("lambda_re").
TEST(SuiteFigures, EveryTitleIsDrawnAsWritten) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  int figures = 0;
  for (const auto& e : experiment_registry()) {
    const std::string folder = s.dir + "/" + e.name;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() != ".gp") continue;
      const std::string name = entry.path().stem().string();
      const std::string script = testing::read_file(entry.path().string());
      if (script.find("\nset terminal gif animate") != std::string::npos) continue;  // a GIF has no SVG text
      const std::string title = script.substr(2, script.find('\n') - 2);  // its first line: "# <title>"
      const auto texts = svg_texts(testing::read_file(folder + "/" + name + ".svg"));
      EXPECT_NE(std::find(texts.begin(), texts.end(), title), texts.end()) << name << ": title '" << title << "'";
      ++figures;
    }
  }
  EXPECT_GT(figures, 50);
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// Every gnuplot script of the quick suite: its folder and name.
std::vector<std::pair<std::string, std::string>> figure_scripts(const std::string& dir) {
  std::vector<std::pair<std::string, std::string>> all;
  for (const auto& e : experiment_registry()) {
    const std::string folder = dir + "/" + e.name;
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.path().extension() == ".gp") all.emplace_back(folder, entry.path().stem().string());
  }
  return all;
}

// A legend entry with nothing drawn (a "run stopped early" dot when no
// run stopped) tells the reader of something that is not there.
TEST(SuiteFigures, EveryLegendEntryHasSomethingDrawn) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  int curves = 0;
  for (const auto& [folder, name] : figure_scripts(s.dir)) {
    const std::string script = testing::read_file(folder + "/" + name + ".gp");
    const auto drawn = plotted_curves(folder, name);
    for (const auto& curve : drawn) {
      ++curves;
      if (curve.in_range > 0) continue;
      // A legend entry alone (gnuplot's keyentry) stands for what is drawn elsewhere: a shared
      // key's entry for the panels' curves of that title, which must have points; a vertical
      // line's entry for its arrow across the panel.
      const std::string titled = "title '" + curve.title + "'";
      const size_t strip = script.find("# the shared key");
      const bool key_only = (strip != std::string::npos && script.find(titled, strip) != std::string::npos) ||
                            script.find("keyentry with lines") != std::string::npos;
      const bool drawn_elsewhere = std::any_of(drawn.begin(), drawn.end(), [&](const Curve& c) {
        return c.title == curve.title && c.in_range > 0;
      });
      const bool vertical_line = script.find(", graph 0 to ") != std::string::npos;
      if (key_only && (drawn_elsewhere || vertical_line)) continue;
      ADD_FAILURE() << name << ": legend entry '" << curve.title << "' has no point drawn";
    }
  }
  EXPECT_GT(curves, 300);
}

// The figure's caption in report.md: the line two below its image.
std::string caption_of(const std::string& md, const std::string& folder, const std::string& name) {
  const std::string image = "(" + fs::path(folder).filename().string() + "/" + name + ".png)";
  const size_t at = md.find(image);
  if (at == std::string::npos) return "";
  const size_t start = md.find("\n\n", at) + 2;
  return md.substr(start, md.find('\n', start) - start);
}

// The legend name a caption uses for a curve: its title up to ": " or " (".
std::string curve_name(const std::string& title) {
  return title.substr(0, std::min(title.find(": "), title.find(" (")));
}

// Whether a sentence names `n` as a word of a list (" n," " n;" " n." " n ").
bool names(const std::string& sentence, const std::string& n) {
  for (const char* end : {" ", ",", ";", "."})
    if (sentence.find(" " + n + end) != std::string::npos) return true;
  return false;
}

bool is_marker(const std::string& title) {
  for (const char* overlay : {"stable everywhere searched", "no interval", "numerical failure above", "slope dropped"})
    if (title == overlay) return true;
  return title.ends_with(": every run failed");
}

// Curves drawn on top of each other are named in the caption, and only
// those. Coincidence is recomputed here from the points gnuplot itself read (same x, y
// within 2 %), independently of the C++ that wrote the sentence.
TEST(SuiteFigures, CaptionNamesExactlyTheCurvesDrawnOnTopOfEachOther) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string md = testing::read_file(s.dir + "/report.md");
  int pairs = 0;
  for (const auto& [folder, name] : figure_scripts(s.dir)) {
    if (name.rfind("stability-regions", 0) == 0) continue;  // maps, not curves
    if (testing::read_file(folder + "/" + name + ".gp").find("with boxes") != std::string::npos) continue;  // bars
    const std::string caption = caption_of(md, folder, name);
    if (caption.empty()) continue;  // not in the report
    const size_t said = caption.find("Drawn on top of each other");
    const std::string sentence =
        said == std::string::npos ? "" : caption.substr(said, caption.find('.', caption.find("):", said)) - said + 1);
    const auto curves = plotted_curves(folder, name);
    for (size_t i = 0; i < curves.size(); ++i)
      for (size_t j = i + 1; j < curves.size(); ++j) {
        // One series drawn again under the same title (the exact solution in grey beneath
        // every panel of a figure of panels) is not two curves hiding each other.
        if (curves[i].title == curves[j].title) continue;
        // Markers laid over other curves' points (stability's "stable everywhere searched",
        // work-precision's crosses at a fixed height for a solver whose every run failed) mark
        // points, they are not curves: the caption's own sentences name what they mark.
        if (is_marker(curves[i].title) || is_marker(curves[j].title)) continue;
        const auto& a = curves[i].points;
        const auto& b = curves[j].points;
        bool same = a.size() == b.size() && a.size() >= 2;
        for (size_t k = 0; same && k < a.size(); ++k)
          same = std::abs(a[k].first - b[k].first) <= 1e-9 * std::abs(a[k].first) &&
                 std::abs(a[k].second - b[k].second) <= 0.02 * std::max(std::abs(a[k].second), std::abs(b[k].second));
        const std::string na = curve_name(curves[i].title), nb = curve_name(curves[j].title);
        if (same) {
          ++pairs;
          EXPECT_TRUE(names(sentence, na)) << name << ": " << na << " and " << nb << " coincide; caption: " << caption;
          EXPECT_TRUE(names(sentence, nb)) << name << ": " << na << " and " << nb << " coincide; caption: " << caption;
        }
      }
    // And every curve the sentence names is drawn on top of another one.
    for (const auto& c : curves) {
      const std::string n = curve_name(c.title);
      if (is_marker(c.title) || !names(sentence, n)) continue;
      if (c.points.size() < 2) continue;  // a shared key's entry: its panels' curves are checked
      bool partner = false;
      for (const auto& d : curves) {
        if (&d == &c || d.title == c.title || d.points.size() != c.points.size() || c.points.size() < 2) continue;
        bool same = true;
        for (size_t k = 0; same && k < c.points.size(); ++k)
          same = std::abs(c.points[k].second - d.points[k].second) <=
                 0.02 * std::max(std::abs(c.points[k].second), std::abs(d.points[k].second));
        partner = partner || same;
      }
      EXPECT_TRUE(partner) << name << ": the caption says " << n << " coincides with another curve; " << sentence;
    }
  }
  EXPECT_GT(pairs, 0);  // the quick suite has such curves (midpoint and the backwind methods on harmonic)
}

}  // namespace
}  // namespace solverlab

namespace solverlab {
namespace {

// A claim figure draws each series as a line through its points: the legend shows a line,
// so the plot must draw one (rows of two series interleaved in the CSV drew lone markers).
TEST(SuiteFigures, ClaimSeriesAreDrawnAsLines) {
  const auto s = testing::cached_suite("quick", "--quick");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  int checked = 0;
  for (const auto& [folder, name] : figure_scripts(s.dir)) {
    if (name.rfind("claim-", 0) != 0) continue;
    for (const auto& c : plotted_curves(folder, name)) {
      if (c.in_range < 2) continue;
      ++checked;
      EXPECT_GT(c.joined, 0) << name << ": series '" << c.title << "' has " << c.in_range << " points and no line";
    }
  }
  EXPECT_GT(checked, 40);
}

}  // namespace
}  // namespace solverlab
