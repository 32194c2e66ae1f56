// CSV as the suite writes and reads it (RFC 4180 quoting: a field with a comma, quote or
// newline is quoted, quotes doubled). The reader names the file and line of anything
// malformed, so `report --from` can say exactly what is wrong. Cells are read by column
// name, never by position: a column added to a table cannot change what a read means.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

using CsvRow = std::vector<std::string>;
class CsvRecord;

// A read of a column the table does not have: a table and the code reading it disagree
// (a bug, not bad input: the suite checks every file's header against the code's).
struct MissingColumn : std::out_of_range {
  using std::out_of_range::out_of_range;
};

struct CsvTable {
  std::string name;    // file stem
  CsvRow header;
  std::vector<CsvRow> rows;
  int column(const std::string& name) const;  // -1 when absent (an optional column)
  // The column's place; throws MissingColumn "NAME.csv has no column 'x' (columns: a, b)".
  size_t column_index(const std::string& name) const;
  // A row of this table, read by name. The record refers to the table and the row: it
  // must not outlive them.
  CsvRecord record(const CsvRow& row) const;
  CsvRecord row(size_t i) const;           // record(rows.at(i))
  std::vector<CsvRecord> records() const;  // every row, in order
};

class CsvRecord {
 public:
  CsvRecord(const CsvTable& table, const CsvRow& row) : table_(&table), row_(&row) {}
  const std::string& text(const std::string& column) const;
  // The cell as a number (format_number's text); throws UsageError naming the table and
  // column when it is not one, e.g. the missing_value of a failed run.
  double number(const std::string& column) const;
  const CsvRow& fields() const { return *row_; }

 private:
  const CsvTable* table_;
  const CsvRow* row_;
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
// A cell as a report shows it: its number to `digits` significant digits (format_significant),
// or the cell itself when it holds none (missing_value, empty).
std::string csv_significant(const std::string& cell, int digits);

}  // namespace solverlab
