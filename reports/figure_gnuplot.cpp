#include "reports/figure_gnuplot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "reports/palette.h"

namespace solverlab {

bool is_described(const Figure& f) { return !f.panels.empty() || !f.frames.empty(); }
bool is_animation(const Figure& f) { return !f.frames.empty(); }

std::string gnuplot_string(const std::string& text) {
  if (text.find('\n') == std::string::npos) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
  }
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') out += "\\n";
    else if (c == '"' || c == '\\') out += std::string("\\") + c;
    else out += c;
  }
  return out + "\"";
}

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

// A column read by name from a table with a header row (set datafile columnheaders).
std::string column_of(const std::string& name) {
  if (name.find_first_of("\"\\\n") != std::string::npos)
    throw std::logic_error("figure: a column name cannot hold a quote or a newline: " + name);
  return "column(\"" + name + "\")";
}

// gnuplot 5.4.4's strcol() cuts a quoted CSV field at its first comma ("a, b" reads as "a";
// measured), so a value the CSV writer would quote can never match: refused, not drawn as
// nothing.
std::string condition(const RowFilter& w) {
  if (w.equals.find_first_of(",\"\n\r") != std::string::npos)
    throw std::logic_error("figure: a row filter's value cannot hold a comma, a quote or a newline: " + w.equals);
  if (w.column.find_first_of("\"\\\n") != std::string::npos)
    throw std::logic_error("figure: a column name cannot hold a quote or a newline: " + w.column);
  return "strcol(\"" + w.column + "\") " + (w.negated ? "ne " : "eq ") + gnuplot_string(w.equals);
}

// The figure's title in lines that fit its width (14-point DejaVu Sans: about 9 px a
// character), broken between words.
std::vector<std::string> wrapped(const std::string& text, int width_px) {
  const size_t most = size_t(std::max(20, width_px / 9));
  std::vector<std::string> lines;
  std::string line;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > most) {
      lines.push_back(line);
      line = word;
    } else {
      line += (line.empty() ? "" : " ") + word;
    }
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string with_style(Mark mark, const Style& s) {
  const std::string colour = " lc rgb '" + s.colour + "'";
  const std::string line = " lw " + number(s.width) + " dt " + std::to_string(s.dash);
  const std::string point = " pt " + std::to_string(s.point) + " ps " + number(s.point_size);
  switch (mark) {
    case Mark::line: return "with lines" + line + colour;
    case Mark::points: return "with points" + point + colour;
    case Mark::line_and_points: return "with linespoints" + line + point + colour;
    case Mark::boxes: return "with boxes fs solid 0.6 border" + colour + colour;
  }
  return "with lines";
}

std::string title_of(const std::string& title) {
  return title.empty() ? "notitle" : "title " + gnuplot_string(title) + " noenhanced";
}

// `key_below`: gnuplot 5.4 places a key below a multiplot panel over its x label unless the
// label reserves a second line (seen in the convergence figures).
void axis_commands(std::string& s, const std::string& a, const Axis& axis, bool key_below = false) {
  s += axis.label.empty() ? "unset " + a + "label\n"
                          : "set " + a + "label " + gnuplot_string(axis.label + (key_below ? "\n" : "")) + " noenhanced\n";
  if (axis.scale == Scale::log)
    s += "set logscale " + a + " 10\nset format " + a + " '10^{%L}'\n";
  else
    s += "set format " + a + " '% h'\n";
  s += "set " + a + "range [" + (axis.min ? number(*axis.min) : "*") + ":" + (axis.max ? number(*axis.max) : "*") + "]\n";
  if (!axis.tics.empty()) {
    s += "set " + a + "tics (";
    for (size_t i = 0; i < axis.tics.size(); ++i)
      s += (i ? ", " : "") + gnuplot_string(axis.tics[i].second) + " " + number(axis.tics[i].first);
    s += ")\nset " + a + "tics noenhanced\n";
  } else if (axis.tic_step && axis.scale == Scale::linear) {
    s += "set " + a + "tics " + number(*axis.tic_step) + " enhanced\n";
  } else {
    s += "set " + a + "tics autofreq enhanced\n";
  }
}

struct Box {
  double x, y, w, h;  // screen fractions
};

// What the shared key lists: each title once, with the look of its first series.
struct KeyEntry {
  std::string title;
  Mark mark;
  Style style;
};

std::vector<KeyEntry> key_entries(const std::vector<Panel>& panels) {
  std::vector<KeyEntry> entries;
  auto add = [&](const std::string& title, Mark mark, const Style& style) {
    if (title.empty()) return;
    for (const auto& e : entries)
      if (e.title == title) return;
    entries.push_back({title, mark, style});
  };
  for (const auto& p : panels) {
    for (const auto& s : p.series) add(s.title, s.mark, style_of(s.look));
    for (const auto& l : p.lines) {
      add(l.title, Mark::line, style_of(l));
    }
  }
  return entries;
}

size_t longest_title(const std::vector<KeyEntry>& entries) {
  size_t n = 0;
  for (const auto& e : entries) n = std::max(n, e.title.size());
  return n;
}

// The datablock of a series' computed points: a header row (set datafile columnheaders
// reads the first row of every data source as names), then x,y rows; NA where not finite.
std::string datablock(const std::string& name, const Series& series) {
  std::string s = name + " << EOD\nx,y\n";
  for (const auto& [x, y] : series.points)
    s += (std::isfinite(x) ? number(x) : "NA") + "," + (std::isfinite(y) ? number(y) : "NA") + "\n";
  return s + "EOD\n";
}

std::string block_name(size_t frame, size_t panel, size_t series) {
  return "$points_" + std::to_string(frame) + "_" + std::to_string(panel) + "_" + std::to_string(series);
}

std::string series_element(const Figure& f, const Series& s, const std::string& block) {
  std::string style = with_style(s.mark, style_of(s.look));
  if (s.mark == Mark::line_and_points && s.marker_every > 1) style += " pi " + std::to_string(s.marker_every);
  style += " " + title_of(s.title);
  if (s.x.empty()) return block + " using 1:2 " + style;
  std::vector<std::string> conditions;
  for (const auto& w : s.where) conditions.push_back(condition(w));
  if (s.rows)
    conditions.push_back("$0 >= " + std::to_string((*s.rows)[0]) + " && $0 <= " + std::to_string((*s.rows)[1]));
  std::string y = column_of(s.y);
  if (!conditions.empty()) {
    std::string all;
    for (const auto& c : conditions) all += (all.empty() ? "" : " && ") + c;
    y = "(" + all + ") ? " + y + " : NaN";
  }
  const std::string table = s.table.empty() ? f.table : s.table;
  return gnuplot_string(table + ".csv") + " using (" + column_of(s.x) + "):(" + y + ") " + style;
}

// Everything a panel sets, so that no setting of the panel before leaks into it.
const char* const kPanelReset =
    "unset logscale\nunset label\nunset arrow\nunset colorbox\nunset cblabel\nset border\nset tics\n"
    "set autoscale\nset mxtics default\nset mytics default\nset grid lc rgb '#dddddd'\n";

std::string panel_commands(const Figure& f, const Panel& p, const Box& box, bool key_shared, size_t frame,
                           size_t index) {
  std::string comment = p.title;  // a title of two lines (an animation's panel) is one comment line
  std::replace(comment.begin(), comment.end(), '\n', ' ');
  std::string s = std::string("# panel ") + std::to_string(index + 1) + (comment.empty() ? "" : ": " + comment) + "\n";
  s += kPanelReset;
  s += "set origin " + number(box.x) + "," + number(box.y) + "\n";
  s += std::string("set size ") + (p.equal_aspect ? "ratio -1 " : "noratio ") + number(box.w) + "," + number(box.h) + "\n";
  s += p.title.empty() ? "unset title\n" : "set title " + gnuplot_string(p.title) + " font ',12' noenhanced\n";
  axis_commands(s, "x", p.x, !key_shared && p.key == KeyPlace::below);
  axis_commands(s, "y", p.y);
  if (key_shared || p.key == KeyPlace::none)
    s += "unset key\n";
  else if (p.key == KeyPlace::below)
    s += "set key outside below center horizontal box opaque font ',10' spacing 0.9 noenhanced\n";
  else
    s += "set key outside right top vertical box opaque font ',10' spacing 0.9 noenhanced\n";
  for (const auto& l : p.labels)
    s += "set label " + gnuplot_string(l.text) + " at " + (l.in_panel ? "graph " : "first ") + number(l.x) + "," +
         (l.in_panel ? "graph " : "first ") + number(l.y) + " front noenhanced\n";
  std::vector<std::string> elements;
  if (p.colour_map) {
    const ColourMap& m = *p.colour_map;
    if (!m.stops.empty()) {
      s += "set palette defined (";
      for (size_t i = 0; i < m.stops.size(); ++i)
        s += (i ? ", " : "") + number(m.stops[i].first) + " '" + m.stops[i].second + "'";
      s += ")\n";
    }
    s += "set cbrange [" + number(m.min) + ":" + number(m.max) + "]\n";
    if (!m.label.empty()) s += "set cblabel " + gnuplot_string(m.label) + " noenhanced\n";
    if (!m.tics.empty()) {
      s += "set cbtics (";
      for (size_t i = 0; i < m.tics.size(); ++i)
        s += (i ? ", " : "") + gnuplot_string(m.tics[i].second) + " " + number(m.tics[i].first);
      s += ")\nset cbtics noenhanced\n";
    } else {
      s += "set cbtics autofreq\n";
    }
    s += m.bar ? "set colorbox\n" : "unset colorbox\n";
    elements.push_back(gnuplot_string((m.table.empty() ? f.table : m.table) + ".csv") + " using (" + column_of(m.x) +
                       "):(" + column_of(m.y) + "):(" + column_of(m.value) + ") with image notitle");
  }
  std::vector<std::string> titled;  // a title repeated in a panel (one thing in pieces) is listed once
  for (size_t i = 0; i < p.series.size(); ++i) {
    Series s = p.series[i];
    if (std::find(titled.begin(), titled.end(), s.title) != titled.end()) s.title = "";
    else if (!s.title.empty()) titled.push_back(s.title);
    elements.push_back(series_element(f, s, block_name(frame, index, i)));
  }
  for (const auto& l : p.lines) {
    const Style st = style_of(l);
    const std::string look = " lw " + number(st.width) + " dt " + std::to_string(st.dash) + " lc rgb '" + st.colour + "'";
    // An arrow spans the whole panel (a plotted constant would span only the data's x range);
    // its legend entry is a curve with no point.
    const Scale scale = l.vertical ? p.x.scale : p.y.scale;
    if (scale == Scale::log && !(l.at > 0)) continue;
    s += l.vertical ? "set arrow from " + number(l.at) + ", graph 0 to " + number(l.at) + ", graph 1 nohead" + look + " front\n"
                    : "set arrow from graph 0, first " + number(l.at) + " to graph 1, first " + number(l.at) + " nohead" + look + " front\n";
    // Horizontal: the constant itself over the data's x range (points gnuplot counts as
    // drawn, and the y range includes it); vertical: a legend entry alone (gnuplot's keyentry).
    if (!l.title.empty())
      elements.push_back((l.vertical ? std::string("keyentry") : number(l.at)) + " with lines" + look + " " + title_of(l.title));
  }
  if (elements.empty()) elements.push_back("NaN notitle");
  s += "plot ";
  for (size_t i = 0; i < elements.size(); ++i) s += (i ? ", \\\n     " : "") + elements[i];
  return s + "\n";
}

// One multiplot: the title band, the grid of panels, the shared key's strip.
std::string page(const Figure& f, const std::vector<Panel>& panels, size_t frame) {
  const auto title_lines = wrapped(f.title, f.width);
  const double title_px = title_lines.empty() ? 10 : 14 + 22.0 * double(title_lines.size());
  std::string title;
  for (const auto& l : title_lines) title += (title.empty() ? "" : "\n") + l;
  std::string s = "set multiplot title " + gnuplot_string(title) + " font ',14' noenhanced\n";
  const bool shared = f.shared_key && panels.size() > 1;
  const auto entries = shared ? key_entries(panels) : std::vector<KeyEntry>{};
  const double key_char_px = 7.0, sample_px = 70;
  const bool key_below = shared && panels.front().key == KeyPlace::below;
  double key_w = 0, key_h = 0;  // screen fractions of the shared key's strip
  if (shared && !entries.empty()) {
    const double entry_px = double(longest_title(entries)) * key_char_px + sample_px;
    if (key_below) {
      const double per_row = std::max(1.0, std::floor((f.width - 40) / entry_px));
      key_h = (24 + 20 * std::ceil(double(entries.size()) / per_row)) / f.height;
    } else {
      key_w = std::min(0.4, (entry_px + 30) / f.width);
    }
  }
  const size_t columns = size_t(std::max(1, f.columns));
  const size_t rows = (panels.size() + columns - 1) / columns;
  const double top = 1 - title_px / f.height;
  const double cell_w = (1 - key_w) / double(columns), cell_h = (top - key_h) / double(rows);
  for (size_t i = 0; i < panels.size(); ++i) {
    const Box box{double(i % columns) * cell_w, top - double(i / columns + 1) * cell_h, cell_w, cell_h};
    s += panel_commands(f, panels[i], box, shared, frame, i);
  }
  if (shared && !entries.empty()) {
    s += "# the shared key\n";
    s += kPanelReset;
    s += key_below ? "set origin 0,0\nset size noratio 1," + number(key_h) + "\n"
                   : "set origin " + number(1 - key_w) + "," + number(key_h) + "\nset size noratio " + number(key_w) +
                         "," + number(top - key_h) + "\n";
    s += "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset grid\n"
         "set xrange [0:1]\nset yrange [0:1]\n";
    s += key_below ? "set key inside center center horizontal box opaque font ',10' noenhanced\n"
                   : "set key inside center top vertical box opaque font ',10' spacing 0.9 noenhanced\n";
    s += "plot ";
    for (size_t i = 0; i < entries.size(); ++i)
      s += (i ? ", \\\n     " : "") + std::string("NaN ") + with_style(entries[i].mark, entries[i].style) + " " +
           title_of(entries[i].title);
    s += "\n";
  }
  return s + "unset multiplot\n";
}

}  // namespace

std::string gnuplot_body(const Figure& f) {
  std::string s = "set datafile columnheaders\n";
  const std::vector<std::vector<Panel>> pages = f.frames.empty() ? std::vector<std::vector<Panel>>{f.panels} : f.frames;
  for (size_t frame = 0; frame < pages.size(); ++frame)
    for (size_t p = 0; p < pages[frame].size(); ++p)
      for (size_t i = 0; i < pages[frame][p].series.size(); ++i)
        if (pages[frame][p].series[i].x.empty()) s += datablock(block_name(frame, p, i), pages[frame][p].series[i]);
  for (size_t frame = 0; frame < pages.size(); ++frame) s += page(f, pages[frame], frame);
  return s;
}

}  // namespace solverlab
