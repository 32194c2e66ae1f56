// A result (a score, a cheapest-solver answer) as one list of named fields, written as a
// JSON object and as a CSV header and row from that one list, so the formats cannot drift
// apart.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace solverlab {

struct ResultField {
  std::string key;
  std::optional<std::string> value;  // nullopt: null in JSON, empty in CSV
  bool is_text = false;              // quoted in JSON
  bool optional_key = false;         // left out of the JSON and empty in CSV (dt of an adaptive run)
};

// A number's field value: format_number, or nullopt when absent or not finite (JSON has no NaN).
std::optional<std::string> field_number(std::optional<double> x);
std::string field_boolean(bool b);  // "true" / "false"

std::string fields_json(const std::vector<ResultField>& fields);
std::string fields_csv_header(const std::vector<ResultField>& fields);  // without the newline
std::string fields_csv_row(const std::vector<ResultField>& fields);     // without the newline

}  // namespace solverlab
