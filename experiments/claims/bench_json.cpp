#include "experiments/claims/bench_json.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/errors.h"
#include "support/format.h"

namespace solverlab {
namespace {

class Reader {
 public:
  Reader(std::string s, std::string path) : s_(std::move(s)), path_(std::move(path)) {}

  std::vector<BenchRow> file() {
    std::vector<BenchRow> rows;
    bool found = false;
    expect('{');
    if (peek() != '}') do {
      const std::string key = string();
      expect(':');
      if (key == "benchmarks") found = true, benchmarks(rows);
      else skip();
    } while (comma());
    expect('}');
    if (!found) fail("no \"benchmarks\" array");
    return rows;
  }

 private:
  void benchmarks(std::vector<BenchRow>& rows) {
    expect('[');
    if (peek() != ']') do {
      BenchRow row;
      expect('{');
      if (peek() != '}') do {
        const std::string key = string();
        expect(':');
        const char c = peek();
        if (c == '"') row.text[key] = string();
        else if (c == 't' || c == 'f') row.text[key] = word();
        else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) row.number[key] = number();
        else skip();
      } while (comma());
      expect('}');
      rows.push_back(std::move(row));
    } while (comma());
    expect(']');
  }
  char peek() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool comma() {
    if (peek() != ',') return false;
    ++i_;
    return true;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;  // benchmark names need no \u escapes
      out += s_[i_++];
    }
    expect('"');
    return out;
  }
  std::string word() {
    std::string out;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) out += s_[i_++];
    return out;
  }
  double number() {
    const char* start = s_.c_str() + i_;
    char* end = nullptr;
    const double x = std::strtod(start, &end);
    if (end == start) fail("expected a number");
    i_ += size_t(end - start);
    return x;
  }
  void skip() {  // any value
    const char c = peek();
    if (c == '"') string();
    else if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i_;
      if (peek() != close) do {
        if (c == '{') string(), expect(':');
        skip();
      } while (comma());
      expect(close);
    } else if (std::isalpha(static_cast<unsigned char>(c))) word();
    else number();
  }
  [[noreturn]] void fail(const std::string& what) {
    throw UsageError(path_ + ": not a Google Benchmark JSON file (" + what + " at offset " + std::to_string(i_) + ")");
  }
  std::string s_, path_;
  size_t i_ = 0;
};

}  // namespace

std::vector<BenchRow> read_benchmark_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return Reader(ss.str(), path).file();
}

}  // namespace solverlab
