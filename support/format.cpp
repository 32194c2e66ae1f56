#include "support/format.h"

#include "support/errors.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace solverlab {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, end);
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

std::string format_order(double order) { return format_fixed(order, 2); }

std::optional<double> parse_number(const std::string& text) {
  double x;
  const char* first = text.data();
  if (!text.empty() && *first == '+') ++first;
  auto [end, ec] = std::from_chars(first, text.data() + text.size(), x);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return x;
}

double parse_number_or_throw(const std::string& text, const std::string& option) {
  const auto x = parse_number(text);
  if (!x) throw UsageError("--" + option + "='" + text + "' is not a number");
  return *x;
}

}  // namespace solverlab
