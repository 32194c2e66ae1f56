// Fuzzes parse_csv, the reader of `report --from`: malformed text must be a UsageError
// naming where; text it accepts must have every row as wide as the header and must
// survive a round trip through csv_line unchanged. Anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "support/csv.h"
#include "support/errors.h"

using namespace solverlab;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  CsvTable table;
  try {
    table = parse_csv(text, "fuzz.csv");
  } catch (const UsageError& e) {
    if (std::string(e.what()).rfind("fuzz.csv:", 0) != 0) std::abort();  // must say where
    return 0;
  }
  std::string again = csv_line(table.header) + "\n";
  for (const auto& row : table.rows) {
    if (row.size() != table.header.size()) std::abort();
    again += csv_line(row) + "\n";
  }
  const CsvTable back = parse_csv(again, "round-trip.csv");  // must not throw
  if (back.header != table.header || back.rows != table.rows) std::abort();
  return 0;
}
