// CSV as the suite writes and reads it (RFC 4180 quoting: a field with a comma, quote or
// newline is quoted, quotes doubled). The reader names the file and line of anything
// malformed, so `report --from` can say exactly what is wrong.
#pragma once

#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

using CsvRow = std::vector<std::string>;

struct CsvTable {
  std::string name;    // file stem
  CsvRow header;
  std::vector<CsvRow> rows;
  int column(const std::string& name) const;  // -1 when absent
};

std::string csv_field(const std::string& text);
std::string csv_line(const CsvRow& fields);  // without the newline

// Parses CSV text; throws UsageError "<where>:<line>: <what>" when a row has a different
// number of fields than the header, a quote is unterminated, or the text is empty.
CsvTable parse_csv(const std::string& text, const std::string& where);
CsvTable read_csv(const std::string& path);  // throws UsageError when unreadable

// The marker written in place of a number that does not exist (a failed or unstable
// run's error): never NaN, which a plot would take for data. gnuplot skips it
// (`set datafile missing "NA"`).
inline constexpr const char* missing_value = "NA";
std::string csv_number(double x);  // format_number, or missing_value when not finite

}  // namespace solverlab
