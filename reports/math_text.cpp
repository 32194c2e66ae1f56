#include "reports/math_text.h"

#include <cctype>
#include <map>

#include "reports/markup.h"

namespace solverlab {

namespace {

// TeX control words the notes use, and a few more of the same kind, as Unicode
// (The TeXbook, ch. 17 and appendix F, for the symbols' meaning).
const std::map<std::string, std::string>& symbols() {
  static const std::map<std::string, std::string> s = {
      {"rightarrow", "→"}, {"to", "→"}, {"leftarrow", "←"}, {"Rightarrow", "⇒"}, {"infty", "∞"},
      {"approx", "≈"}, {"cdot", "·"}, {"times", "×"}, {"le", "≤"}, {"leq", "≤"}, {"ge", "≥"},
      {"geq", "≥"}, {"ne", "≠"}, {"neq", "≠"}, {"pm", "±"}, {"partial", "∂"}, {"nabla", "∇"},
      {"sum", "∑"}, {"int", "∫"}, {"Delta", "Δ"}, {"delta", "δ"}, {"alpha", "α"}, {"beta", "β"},
      {"gamma", "γ"}, {"epsilon", "ε"}, {"varepsilon", "ε"}, {"theta", "θ"}, {"lambda", "λ"},
      {"mu", "μ"}, {"pi", "π"}, {"rho", "ρ"}, {"sigma", "σ"}, {"tau", "τ"}, {"phi", "φ"},
      {"omega", "ω"}, {"Omega", "Ω"}, {"ldots", "…"}, {"dots", "…"}, {"quad", " "}, {"qquad", "  "},
      {",", " "}, {";", " "}, {"!", ""}, {" ", " "}, {"{", "{"}, {"}", "}"}, {"|", "‖"}, {"%", "%"},
      {"left", ""}, {"right", ""}, {"displaystyle", ""}};
  return s;
}

enum class Out { html, plain };

// Renders the TeX `t` (the inside of one $...$), from `i` up to the end or an unmatched '}'.
class TexReader {
 public:
  TexReader(const std::string& t, Out out) : t_(t), out_(out) {}
  std::string all() {
    std::string r;
    while (i_ < t_.size()) r += item();
    return r;
  }

 private:
  // One braced group's content, or one character / control word when there is no brace.
  std::string argument() {
    while (i_ < t_.size() && t_[i_] == ' ') ++i_;
    if (i_ >= t_.size()) return "";
    if (t_[i_] != '{') return item();
    ++i_;
    std::string r;
    while (i_ < t_.size() && t_[i_] != '}') r += item();
    if (i_ < t_.size()) ++i_;  // the '}'
    return r;
  }
  static bool simple(const std::string& s) {  // needs no parentheses around it in a/b
    for (char c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') return false;
    return true;
  }
  std::string escape(char c) const { return out_ == Out::html ? html_escape(std::string(1, c)) : std::string(1, c); }
  std::string item() {
    const char c = t_[i_++];
    if (c == '{') {  // a group: its content
      std::string r;
      while (i_ < t_.size() && t_[i_] != '}') r += item();
      if (i_ < t_.size()) ++i_;
      return r;
    }
    if (c == '}') return "";
    if (c == '_' || c == '^') {
      const std::string a = argument();
      if (out_ == Out::html) return (c == '_' ? "<sub>" : "<sup>") + a + (c == '_' ? "</sub>" : "</sup>");
      const bool grouped = a.size() > 1 && a.front() == '(' && a.back() == ')';  // ^{(0)}: already
      return std::string(1, c) + (a.size() > 1 && !simple(a) && !grouped ? "(" + a + ")" : a);
    }
    if (c != '\\') return escape(c);
    std::string word;
    if (i_ < t_.size() && !std::isalpha(static_cast<unsigned char>(t_[i_]))) {
      word = std::string(1, t_[i_++]);
    } else {
      while (i_ < t_.size() && std::isalpha(static_cast<unsigned char>(t_[i_]))) word += t_[i_++];
    }
    if (word == "frac") {
      const std::string n = argument(), d = argument();
      auto wrap = [](const std::string& s) { return simple(s) ? s : "(" + s + ")"; };
      if (out_ == Out::html && n == "1" && d == "2") return "½";
      return wrap(n) + "/" + wrap(d);
    }
    if (word == "sqrt") return "√(" + argument() + ")";
    if (word == "text" || word == "mathrm" || word == "operatorname" || word == "mathit") return argument();
    if (word == "mathbf" || word == "boldsymbol" || word == "vec") {
      const std::string a = argument();
      return out_ == Out::html ? "<b>" + a + "</b>" : a;
    }
    if (word == "dot" || word == "ddot") {  // s1\dot{} in the notes: a dot over what precedes
      const std::string a = argument();
      return a + (word == "dot" ? "\u0307" : "\u0308");
    }
    if (const auto s = symbols().find(word); s != symbols().end()) return s->second;
    return word;  // an unknown control word: its name, never a backslash
  }

  const std::string& t_;
  Out out_;
  size_t i_ = 0;
};

std::string render(const std::string& s, Out out) {
  std::string r;
  size_t i = 0;
  while (i < s.size()) {
    const size_t open = s.find('$', i);
    const auto text = [&](size_t end) {
      const std::string part = s.substr(i, end - i);
      r += out == Out::html ? html_escape(part) : part;
    };
    if (open == std::string::npos) {
      text(s.size());
      break;
    }
    text(open);
    const size_t width = s.compare(open, 2, "$$") == 0 ? 2 : 1;
    const size_t close = s.find(std::string(width, '$'), open + width);
    if (close == std::string::npos) {  // a lone dollar: dropped (see math_text.h)
      i = open + width;
      continue;
    }
    const std::string tex = s.substr(open + width, close - open - width);
    const std::string math = TexReader(tex, out).all();
    r += out == Out::html ? "<span class=\"math\">" + math + "</span>" : math;
    i = close + width;
  }
  return r;
}

}  // namespace

std::string html_text(const std::string& s) { return render(s, Out::html); }
std::string plain_text(const std::string& s) { return render(s, Out::plain); }

}  // namespace solverlab
