#include "support/format.h"

#include "support/errors.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace solverlab {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 170000
  // libc++ before 17 (Emscripten 3.1's, the lab's wasm build) has no floating-point
  // to_chars. Its shortest form, rebuilt: the fewest significant digits that read back to x
  // (musl's printf and strtod round correctly), written fixed or scientific, whichever is
  // shorter, fixed on a tie ([charconv.to.chars]: 100, 0.001, 1e-05, 1e+16).
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, x);
    if (std::strtod(buffer, nullptr) == x) break;
  }
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, x);
  const std::string scientific = buffer;
  const int exponent = std::atoi(scientific.c_str() + scientific.find('e') + 1);
  std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, digits - 1 - exponent), x);
  const std::string fixed = buffer;
  return fixed.size() <= scientific.size() ? fixed : scientific;
#else
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
#endif
}

std::string format_significant(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string format_fixed(double x, int decimals) {
  char buffer[352];  // %f of the largest double has 309 digits before the point
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

namespace {

bool part_of_name(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

// Significant digits of a decimal literal: its mantissa's digits without the leading zeros.
int significant_digits(const std::string& literal) {
  int count = 0;
  bool leading = true;
  for (char c : literal) {
    if (c == 'e' || c == 'E') break;
    if (!std::isdigit(static_cast<unsigned char>(c))) continue;
    if (leading && c == '0') continue;
    leading = false;
    ++count;
  }
  return count;
}

}  // namespace

std::string round_numbers_in(const std::string& text, int digits) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const bool starts_number = std::isdigit(static_cast<unsigned char>(text[i])) &&
                               (i == 0 || !part_of_name(text[i - 1])) &&
                               !(text[i] == '0' && i + 1 < text.size() && (text[i + 1] == 'x' || text[i + 1] == 'X'));
    if (!starts_number) {
      out += text[i++];
      continue;
    }
    char* end = nullptr;
    const double value = std::strtod(text.c_str() + i, &end);
    size_t stop = size_t(end - text.c_str());
    const std::string literal = text.substr(i, stop - i);
    const bool decimal = literal.find_first_of(".eE") != std::string::npos;
    // "1.74.0" or "2.5x": not a number of its own; copy up to the end of the word.
    const bool followed_by_name = stop < text.size() && part_of_name(text[stop]) &&
                                  !(text[stop] == '.' && (stop + 1 == text.size() || !std::isdigit(static_cast<unsigned char>(text[stop + 1]))));
    if (followed_by_name) {
      while (stop < text.size() && part_of_name(text[stop])) ++stop;
      out += text.substr(i, stop - i);
    } else if (decimal && significant_digits(literal) > digits) {
      out += format_significant(value, digits);
    } else {
      out += literal;
    }
    i = stop;
  }
  return out;
}

std::string format_order(double order) { return format_fixed(order, 2); }

std::optional<double> parse_number(const std::string& text) {
  double x;
  const char* first = text.data();
  if (!text.empty() && *first == '+') ++first;
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 200000
  // libc++ before 20 (Emscripten 3.1's, the lab's wasm build) has no floating-point
  // from_chars. musl's strtod rounds correctly too; what from_chars refuses is refused here
  // as well: white space or a sign after the optional '+', hexadecimal, and out of range.
  if (text.empty() || std::isspace(static_cast<unsigned char>(*first)) || *first == '+') return std::nullopt;
  const char* digits = first + (*first == '-');
  if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  x = std::strtod(first, &end);
  if (errno == ERANGE || end != text.data() + text.size()) return std::nullopt;
#else
  auto [end, ec] = std::from_chars(first, text.data() + text.size(), x);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
#endif
  return x;
}

double parse_number_or_throw(const std::string& text, const std::string& option) {
  const auto x = parse_number(text);
  if (!x) throw UsageError("--" + option + "='" + text + "' is not a number");
  return *x;
}

}  // namespace solverlab
