// Numbers as text, one way everywhere: the shortest text that reads back to the same double.
#pragma once

#include <optional>
#include <string>

namespace solverlab {

std::string format_number(double x);  // round-trip exact; "nan", "inf", "-inf" when not finite

// The number a user typed: the whole text must be one (a leading '+' allowed), else nullopt.
std::optional<double> parse_number(const std::string& text);
// The same, or a UsageError "--<option>='text' is not a number".
double parse_number_or_throw(const std::string& text, const std::string& option);

}  // namespace solverlab
