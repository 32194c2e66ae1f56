// A minimal JSON writer for result objects: one object per call of begin()/end(), keys
// in the order written, numbers round-trip exact, NaN and infinities as null (JSON has
// no such numbers, and a result must never pass one off as data).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace solverlab {

class JsonObject {
 public:
  JsonObject& number(const std::string& key, double value);
  JsonObject& number(const std::string& key, std::optional<double> value);
  JsonObject& integer(const std::string& key, long value);
  JsonObject& text(const std::string& key, const std::string& value);
  JsonObject& text(const std::string& key, std::optional<std::string> value);
  JsonObject& boolean(const std::string& key, bool value);
  JsonObject& numbers(const std::string& key, const std::vector<double>& values);
  // An array of strings, an empty string written as null.
  JsonObject& texts_or_null(const std::string& key, const std::vector<std::string>& values);
  JsonObject& raw(const std::string& key, const std::string& json);  // a nested value
  std::string str() const { return "{" + body_ + "}"; }

 private:
  JsonObject& add(const std::string& key, const std::string& json);
  std::string body_;
};

std::string json_string(const std::string& s);
std::string json_number(double x);

}  // namespace solverlab
