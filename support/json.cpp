#include "support/json.h"
#include "support/format.h"

#include <cmath>
#include <cstdio>


namespace solverlab {

std::string json_string(const std::string& s) {
  std::string r = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      r += '\\';
      r += char(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      r += buffer;
    } else {
      r += char(c);
    }
  }
  return r + "\"";
}

std::string json_number(double x) { return std::isfinite(x) ? format_number(x) : "null"; }

JsonObject& JsonObject::add(const std::string& key, const std::string& json) {
  if (!body_.empty()) body_ += ',';
  body_ += json_string(key);
  body_ += ':';
  body_ += json;
  return *this;
}
JsonObject& JsonObject::number(const std::string& key, double value) {
  return add(key, json_number(value));
}
JsonObject& JsonObject::number(const std::string& key, std::optional<double> value) {
  return add(key, value ? json_number(*value) : "null");
}
JsonObject& JsonObject::integer(const std::string& key, long value) {
  return add(key, std::to_string(value));
}
JsonObject& JsonObject::text(const std::string& key, const std::string& value) {
  return add(key, json_string(value));
}
JsonObject& JsonObject::text(const std::string& key, std::optional<std::string> value) {
  return add(key, value ? json_string(*value) : "null");
}
JsonObject& JsonObject::boolean(const std::string& key, bool value) {
  return add(key, value ? "true" : "false");
}
JsonObject& JsonObject::numbers(const std::string& key, const std::vector<double>& values) {
  std::string r = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) r += ',';
    r += json_number(values[i]);
  }
  r += ']';
  return add(key, r);
}
JsonObject& JsonObject::texts_or_null(const std::string& key,
                                      const std::vector<std::string>& values) {
  std::string r = "[";
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) r += ',';
    r += values[i].empty() ? std::string("null") : json_string(values[i]);
  }
  r += ']';
  return add(key, r);
}

JsonObject& JsonObject::raw(const std::string& key, const std::string& json) {
  return add(key, json);
}

}  // namespace solverlab
