#include "reports/lab_link.h"

#include <cctype>

#include "support/format.h"

namespace solverlab {

namespace {

std::string percent_encoded(const std::string& text, const std::string& also_kept = "") {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' ||
        also_kept.find(char(c)) != std::string::npos) {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace

std::string lab_query(const LabLink& link) {
  std::string q = "scene=" + percent_encoded(link.scene);
  for (const auto& [name, value] : link.parameters)
    q += "&p." + percent_encoded(name) + "=" + percent_encoded(value);
  std::string solvers;
  for (const auto& s : link.solvers) solvers += (solvers.empty() ? "" : ",") + percent_encoded(s);
  q += "&solvers=" + solvers;
  q += "&dt=" + percent_encoded(format_number(link.dt)) + "&t_end=" + percent_encoded(format_number(link.t_end));
  return q;
}

std::string lab_href(const LabLink& link) { return "lab.html?" + lab_query(link); }

}  // namespace solverlab
