#include "support/result_fields.h"

#include <cmath>

#include "support/csv.h"
#include "support/format.h"
#include "support/json.h"

namespace solverlab {

std::optional<std::string> field_number(std::optional<double> x) {
  if (!x || !std::isfinite(*x)) return std::nullopt;
  return format_number(*x);
}

std::string field_boolean(bool b) { return b ? "true" : "false"; }

std::string fields_json(const std::vector<ResultField>& fields) {
  JsonObject o;
  for (const auto& f : fields) {
    if (f.optional_key) continue;
    if (!f.value)
      o.raw(f.key, "null");
    else if (f.is_text)
      o.text(f.key, *f.value);
    else
      o.raw(f.key, *f.value);
  }
  return o.str();
}

std::string fields_csv_header(const std::vector<ResultField>& fields) {
  std::string r;
  for (const auto& f : fields) r += (r.empty() ? "" : ",") + f.key;
  return r;
}

std::string fields_csv_row(const std::vector<ResultField>& fields) {
  std::string r;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) r += ',';
    if (fields[i].value && !fields[i].optional_key) r += csv_field(*fields[i].value);
  }
  return r;
}

}  // namespace solverlab
