#include "json_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace rub::cms::json {

std::string string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string integer(long long x) { return std::to_string(x); }
std::string boolean(bool b) { return b ? "true" : "false"; }

std::string array(const std::vector<std::string>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + values[i];
  return out + "]";
}

std::string numbers(const Eigen::VectorXd& values) {
  std::vector<std::string> v;
  for (Eigen::Index i = 0; i < values.size(); ++i) v.push_back(number(values(i)));
  return array(v);
}

std::string strings(const std::vector<std::string>& values) {
  std::vector<std::string> v;
  for (const auto& s : values) v.push_back(string(s));
  return array(v);
}

std::string object(const Members& members, int level) {
  if (members.empty()) return "{}";
  const std::string pad(static_cast<size_t>(2 * (level + 1)), ' ');
  std::string out = "{\n";
  for (size_t i = 0; i < members.size(); ++i) {
    out += pad + string(members[i].first) + ": " + members[i].second;
    out += i + 1 < members.size() ? ",\n" : "\n";
  }
  return out + std::string(static_cast<size_t>(2 * level), ' ') + "}";
}

std::string inline_object(const Members& members) {
  std::string out = "{";
  for (size_t i = 0; i < members.size(); ++i)
    out += (i ? ", " : "") + string(members[i].first) + ": " + members[i].second;
  return out + "}";
}

}  // namespace rub::cms::json
