#include "support/csv.h"
#include "support/errors.h"
#include "support/format.h"

#include <cmath>
#include <fstream>
#include <sstream>


namespace solverlab {

int CsvTable::column(const std::string& n) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == n) return int(i);
  return -1;
}

size_t CsvTable::column_index(const std::string& n) const {
  const int c = column(n);
  if (c >= 0) return size_t(c);
  std::string present;
  for (const auto& h : header) {
    if (!present.empty()) present += ", ";
    present += h;
  }
  throw MissingColumn(name + ".csv has no column '" + n + "' (columns: " + present + ")");
}

CsvRecord CsvTable::record(const CsvRow& row) const { return CsvRecord(*this, row); }
CsvRecord CsvTable::row(size_t i) const { return record(rows.at(i)); }

std::vector<CsvRecord> CsvTable::records() const {
  std::vector<CsvRecord> all;
  for (const auto& row : rows) all.emplace_back(*this, row);
  return all;
}

const std::string& CsvRecord::text(const std::string& column) const {
  return row_->at(table_->column_index(column));
}

double CsvRecord::number(const std::string& column) const {
  const std::string& cell = text(column);
  const auto x = parse_number(cell);
  if (!x) throw UsageError(table_->name + ".csv: column '" + column + "' holds '" + cell + "', not a number");
  return *x;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string r = "\"";
  for (char c : text) {
    if (c == '"') r += '"';
    r += c;
  }
  r += '"';
  return r;
}

std::string csv_line(const CsvRow& fields) {
  std::string r;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) r += ',';
    r += csv_field(fields[i]);
  }
  return r;
}

std::string csv_number(double x) { return std::isfinite(x) ? format_number(x) : missing_value; }

std::string csv_significant(const std::string& cell, int digits) {
  const auto x = parse_number(cell);
  return x ? format_significant(*x, digits) : cell;
}

CsvTable parse_csv(const std::string& text, const std::string& where) {
  CsvTable table;
  std::vector<CsvRow> records;
  std::vector<int> record_lines;  // where each record starts
  CsvRow row;
  std::string field;
  bool quoted = false, field_started = false;
  int line = 1, record_line = 1;
  auto fail = [&](const std::string& what) {
    throw UsageError(where + ":" + std::to_string(line) + ": " + what);
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"') {
      if (field_started && !field.empty()) fail("quote inside an unquoted field");
      quoted = true;
      field_started = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      field_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      row.push_back(field);
      field.clear();
      field_started = false;
      records.push_back(row);
      record_lines.push_back(record_line);
      row.clear();
      ++line;
      record_line = line;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) fail("unterminated quoted field");
  if (field_started || !row.empty()) {
    fail("last line has no newline (the file is truncated)");
  }
  if (records.empty()) throw UsageError(where + ": empty file (no header)");
  table.header = records[0];
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size())
      throw UsageError(where + ":" + std::to_string(record_lines[r]) + ": " +
                       std::to_string(records[r].size()) + " fields where the header has " +
                       std::to_string(table.header.size()));
    table.rows.push_back(std::move(records[r]));
  }
  return table;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  CsvTable t = parse_csv(ss.str(), path);
  auto slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  t.name = stem.substr(0, stem.rfind(".csv"));
  return t;
}

}  // namespace solverlab
