// Numbers as text, one way everywhere: the shortest text that reads back to the same double.
#pragma once

#include <optional>
#include <string>

namespace solverlab {

std::string format_number(double x);  // round-trip exact; "nan", "inf", "-inf" when not finite

// For text people read (report tables, captions, progress), where the CSV keeps every
// digit: printf's "%.<digits>g" (format_significant(1.23456e-5, 3) is "1.23e-05") and
// "%.<decimals>f" (format_fixed(2.345, 2) is "2.35" or "2.34" as the double rounds).
std::string format_significant(double x, int digits);
std::string format_fixed(double x, int decimals);
// Every decimal number written inside `text` with more than `digits` significant digits,
// rounded by format_significant ("order=1.0057952534280628; dt=0.016666666666666666" reads
// "order=1.01; dt=0.0167"); integers, short numbers, version strings ("1.74.0") and digits
// inside names ("rk4") are left as they are.
std::string round_numbers_in(const std::string& text, int digits);
// An order of convergence wherever one is shown (legends, tables, notes): two decimals,
// rounded, so a legend and a table never disagree (4.0196 is "4.02" in both).
std::string format_order(double order);

// The number a user typed: the whole text must be one (a leading '+' allowed), else nullopt.
std::optional<double> parse_number(const std::string& text);
// The same, or a UsageError "--<option>='text' is not a number".
double parse_number_or_throw(const std::string& text, const std::string& option);

}  // namespace solverlab
